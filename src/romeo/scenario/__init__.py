"""romeo.scenario: scenario files with pass/fail criteria (docs/scenarios.md). ROS-free: schema (load and
validate a file), track (what a run recorded), criteria (verdicts on a track), junit (the result file),
report (pictures of a run), world_plan (a world's obstacles in plan); runner is the ROS layer."""
