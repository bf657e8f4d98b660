"""The thresholds a closed loop is judged by (runtime/simulation/verdict.py, docs/verdicts.md),
dependency-free: the design stage sizes its feasibility check by them (an arm that cannot bear
the force an accepted run leaves is refused before any gain)."""

#: Acceptance of the bundled example; not loosened per run.
ACCEPT_INTENTION_RATIO = 0.10  # rms |x_hd_hat - x_Hd| / rms |x_Hd - x_Hd(0)|, after the first third
ACCEPT_FORCE_RATIO = 0.30  # rms |f| / rms |G_H (x_Hd - x(0))|, over the last fifth
#: Fraction of the samples with some joint's command at its torque limit: a controller that leans
#: on the limit has no authority left (the paper's torques stay within about a fifth of it).
ACCEPT_SATURATION_FRACTION = 0.01
#: Fraction of the periods in which some joint's command changes by its full torque_rate_limit
#: step: a loop that oscillates rides the rate limit (a random 7-joint arm unstable at 1 ms: 0.25,
#: at 2.8 Hz), a stable one hardly touches it (the bundled example 0, stable 3-7 joint arms 0.001).
OSCILLATION_FRACTION = 0.05
#: Peak command over the peak torque the task needs (metrics.torque_need: gravity, the intended
#: motion's inertia, the human's force and nominal friction, per joint; docs/verdicts.md): every
#: bundled example and imported arm stays at or below 3.9 (a UR5 over 8 s), a lurching loop (z
#: with the paper's sign of tau_jfl, eq. 30) reaches 7 to 10.
ACCEPT_TORQUE_NEED_RATIO = 5.0
