# Every anchor after one stereo frame, and what the frame changed.
Header header                # stamp: the frame's; frame_id: odom
Anchor[] anchors
string[] report_kinds        # found, lost, reacquired, choice, not_recognised, conflict
string[] reports             # one sentence each (parallel to report_kinds)
