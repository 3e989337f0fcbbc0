# A small check of the dense family for the test suite: cmpc and the blind tracker on two scenes
# (scenarios/suites/dense.yaml runs all six planners on 20). The tracker meets and is hit by the
# hidden movers in both scenes.
name: dense-quick
description: dense (quick) — cmpc and the tracker on 2 obstacle-dense scenes
planners: [tracker, cmpc]
scenarios:
  - generate: {family: dense, count: 2, first_seed: 1}
seeds: [1]
wall_clock_limit: 900   # s per episode: a hang guard, roomy enough for the ASan+UBSan build of CI
