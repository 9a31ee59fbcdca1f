# Calibration of the testbed (issue: thesis-scale testbed): the conventional planner alone on the
# large homes, in both regimes, to fix each scene family's coverage ceiling, its T50/T75/T90 and
# its longest stall, and from them the comparison times of the scene-completion study (which
# declares them in its own file before it runs).
#
# Seeds: scene seeds 101-103 (large_flat) and 101 (house and office at their largest scale) are
# calibration scenes, used for this and for any tuning; a study reports on other scene seeds.
name: calibration
base_config: ../default.yaml
groups:
  - {approach: conventional, gain_set: conventional}
variants:
  - {name: thesis, base_config: ../regimes/thesis.yaml}
  - {name: sc_explorer, base_config: ../regimes/sc_explorer.yaml}
scenes:
  - {preset: large_flat, seed: 101}
  - {preset: large_flat, seed: 102}
  - {preset: large_flat, seed: 103}
  - {preset: house, seed: 101, size_scale: 1.6}
  - {preset: office, seed: 101, size_scale: 1.6}
seeds: [1, 2, 3]
duration_s: 900
timeout_s: 7200
