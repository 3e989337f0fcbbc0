# A small robustness check for the test suite: the short kinds of the `robust` family (one scene
# each of arc, l_turn, chicane, gap, hairpin, facing_block, narrow_view, slalom) with cmpc and the
# tracker. The full suite is robustness.yaml.
name: robustness-quick
description: robustness (quick) — cmpc and the tracker on 8 short varied scenes
planners: [tracker, cmpc]
scenarios:
  - generate: {family: robust, seeds: {from: 1, to: 4}}
  - generate: {family: robust, seeds: {from: 9, to: 11}}
  - generate: {family: robust, seeds: {from: 13, to: 13}}
seeds: [1]
wall_clock_limit: 900   # s per episode: a hang guard, roomy enough for the ASan+UBSan build of CI (one cmpc episode needed more than 120 s there)
