# Every percept of one stereo frame.
Header header                # stamp: the frame's; frame_id: odom
Percept[] percepts
float64 processing_ms        # wall time the frame took (recognition + anchoring)
