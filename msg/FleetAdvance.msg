# The clock of a split fleet, on /fleet_clock/advance: every manager has completed t (docs/fleets.md).
# Each manager takes the others' vehicles into its registry, hands out the sensors' times up to t, and
# steps its vehicles to t + step.
string clock            # the clock's manager (node name)
float64 t               # s of simulated time
FleetStep[] steps       # every manager's report of t
bool hold               # run control: the fleet holds once t is complete; no manager steps past t until
                        # the clock publishes this advance again with hold false (docs/topics.md#run-time-control)
uint32 run              # the run: 0 from the launch, one more at each reset; what an earlier run sent is ignored
bool reset              # with hold false: the clock's reset releases the hold at t, and every manager starts
                        # over at start_time as run `run` (its components rebuilt, with `seed` if use_seed)
bool use_seed
uint64 seed
