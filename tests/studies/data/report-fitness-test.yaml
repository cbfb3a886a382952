# The fitness test's two predicted events at their cheapest complete run, for the tests of what
# the fitness test writes: the 2-mile run without its fatigue check's solve, one stride replayed.
events: [plank, two_mile_run]
run: {check_fatigue: false, replay_strides: 1}
