# A consumer of the simulator's camera frames says it has processed the frame of `stamp`
# (lock-step: the simulator does not run past a frame until every listed consumer has).
time stamp           # the header.stamp of the processed frame
string consumer      # who acknowledges (the node's name)
