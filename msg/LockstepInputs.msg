# From the simulated clock to an exact participant, on <participant>/lockstep/inputs (docs/fleets.md,
# "Guidance in the loop"): everything the simulation published on the participant's input topics because
# of the times up to t is out, and this is the last header.seq of each (in the order the join listed them).
# The client helper (romeo/ros/participation/participant.h, romeo.lockstep) hands the node every message up
# to those numbers, then asks it to answer t.
float64 t          # s of simulated time
int64[] seqs       # per input topic: header.seq of its last message so far; -1: none yet
bool restart       # run control's reset: the run starts over at t; seqs are the old run's last: drop every
                   # message up to them, reset the node, and answer nothing for this message
