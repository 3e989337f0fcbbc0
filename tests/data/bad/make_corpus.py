#!/usr/bin/env python3
"""Writes the bad-scenario corpus of tests/data/bad/ and its README.md.

Each file is a scenario that occnav must reject with an InputError. Where the error has a line,
the file starts with comment lines the unit test reads:
    # expect-line: N        the 1-based line the message must name (found here by text search)
    # expect-text: S        a substring the message must contain (key path, value, ...)
Run from anywhere: python3 tests/data/bad/make_corpus.py
"""
import os

HERE = os.path.dirname(os.path.abspath(__file__))

# A small valid scenario; each case edits it.
BASE = """name: bad-example
robot:
  length: 0.8
  width: 0.4
  wheelbase: 0.5
  v_ref: 1.8
  start: {x: 0.0, y: 0.0, theta_deg: 0}
  goal: {x: 20.0, y: 0.0}
sensor:
  range: 12.0
  fov_deg: 120
obstacles:
  - {name: Obs1, center: [8.0, 2.0]}
  - name: Obs2
    center: [10.0, 2.0]
    motion: {trigger_distance: 2.0, velocity: -0.8, travel: 3.5}
sim:
  physics_rate: 100
  control_rate: 10
  time_limit: 20
  stop_on_collision: false
"""


def edit(old, new):
    assert old in BASE, old
    return BASE.replace(old, new, 1)


# (file name, what it tests, body, text whose first line is the expected error line or None,
#  expected substrings)
CASES = [
    # ---- broken YAML ----
    ("syntax-unclosed-flow.yaml", "unclosed flow sequence `[8.0, 2.0`",
     edit("center: [8.0, 2.0]}", "center: [8.0, 2.0}"), "center: [8.0, 2.0}", ["YAML syntax error", "[8.0, 2.0}"]),
    ("syntax-bad-indentation.yaml", "a key indented deeper than its siblings",
     edit("  width: 0.4\n", "    width: 0.4\n"), "    width: 0.4", ["YAML syntax error"]),
    ("syntax-tab-indent.yaml", "a tab character in the indentation",
     edit("  width: 0.4\n", "\twidth: 0.4\n"), "\twidth: 0.4", ["tab character"]),
    ("syntax-unterminated-quote.yaml", "a double-quoted string that never ends (it swallows the file)",
     edit("name: bad-example", 'name: "bad-example'), "name:", ["'name'", "longer than the limit"]),
    ("syntax-duplicate-key.yaml", "the same key twice in one map",
     edit("  width: 0.4\n", "  width: 0.4\n  length: 0.9\n"), "  length: 0.9",
     ["duplicate key 'length'", "robot.length", "first given on line"]),
    ("syntax-two-documents.yaml", "two YAML documents separated by ---",
     BASE + "---\nname: second\n", "name: second", ["more than one YAML document"]),
    ("syntax-stray-colon.yaml", "a scalar followed by a stray mapping",
     edit("  v_ref: 1.8\n", "  v_ref: 1.8: 2\n"), "  v_ref: 1.8: 2", ["YAML syntax error"]),
    ("syntax-stray-comma.yaml", "a stray ',' where the document starts (yaml-cpp's LoadAll looped forever; fuzzing)",
     ", 7, 20]\nname: x\n", ", 7, 20]", ["YAML syntax error", "stray ','"]),
    ("syntax-stray-comma-after-list.yaml", "a stray ',' after a top-level list (looped forever; fuzzing)",
     "- a\n, b\n", ", b", ["more than one YAML document"]),
    ("top-level-list.yaml", "the document is a list, not a map",
     "- name: x\n- robot: {}\n", "- name: x", ["expected a map"]),
    ("top-level-scalar.yaml", "the document is a plain string",
     "just some text\n", "just some text", ["expected a map", "just some text"]),
    ("only-comments.yaml", "a file of comments only (no document)",
     "# nothing here\n# still nothing\n", None, ["empty"]),
    # ---- unknown and misspelled keys ----
    ("unknown-key-top.yaml", "an unknown top-level key",
     BASE + "weather: sunny\n", "weather: sunny", ["unknown key 'weather'", "allowed keys"]),
    ("misspelled-key-obstacles.yaml", "`obstacels` for `obstacles` (suggestion)",
     edit("obstacles:\n", "obstacels:\n"), "obstacels:", ["unknown key 'obstacels'", "did you mean 'obstacles'"]),
    ("misspelled-key-wheelbase.yaml", "`wheelbse` in robot (suggestion)",
     edit("  wheelbase: 0.5", "  wheelbse: 0.5"), "  wheelbse: 0.5",
     ["robot.wheelbse", "did you mean 'wheelbase'"]),
    ("misspelled-key-fov.yaml", "`fov` (radians-looking) for `fov_deg`",
     edit("  fov_deg: 120", "  fov: 120"), "  fov: 120", ["sensor.fov", "did you mean 'fov_deg'"]),
    ("unknown-key-obstacle.yaml", "an unknown key inside an obstacle",
     edit("{name: Obs1, center: [8.0, 2.0]}", "{name: Obs1, center: [8.0, 2.0], colour: red}"),
     "colour: red", ["obstacles[0].colour", "unknown key 'colour'"]),
    ("unknown-key-motion.yaml", "`speed` for `velocity` in a motion",
     edit("velocity: -0.8", "speed: -0.8"), "speed: -0.8", ["obstacles[1].motion.speed", "unknown key 'speed'"]),
    ("unknown-key-start.yaml", "`theta` (no unit) in the start pose",
     edit("theta_deg: 0", "theta: 0"), "theta: 0", ["robot.start.theta", "did you mean 'theta_deg'"]),
    # ---- missing required fields ----
    ("missing-name.yaml", "no `name`",
     edit("name: bad-example\n", ""), None, ["missing required key 'name'"]),
    ("missing-robot.yaml", "no `robot` section",
     "name: x\nsim: {physics_rate: 100, control_rate: 10}\n", None, ["missing required key 'robot'"]),
    ("missing-start.yaml", "robot without `start`",
     edit("  start: {x: 0.0, y: 0.0, theta_deg: 0}\n", ""), None, ["robot.start", "missing required key 'start'"]),
    ("missing-goal-y.yaml", "goal without `y`",
     edit("goal: {x: 20.0, y: 0.0}", "goal: {x: 20.0}"), "  goal: {x: 20.0}",
     ["robot.goal.y", "missing required key 'y'"]),
    ("missing-obstacle-center.yaml", "an obstacle without `center`",
     edit("{name: Obs1, center: [8.0, 2.0]}", "{name: Obs1, size: [1.5, 1.5]}"), "{name: Obs1, size",
     ["obstacles[0].center", "missing required key 'center'"]),
    ("missing-obstacle-name.yaml", "an obstacle without `name`",
     edit("{name: Obs1, center: [8.0, 2.0]}", "{center: [8.0, 2.0]}"), "{center: [8.0, 2.0]}",
     ["obstacles[0].name", "missing required key 'name'"]),
    # ---- wrong types ----
    ("type-length-word.yaml", "a word where a number belongs",
     edit("length: 0.8", "length: long"), "length: long", ["robot.length", "expected a number", "long"]),
    ("type-length-quoted.yaml", "a quoted number",
     edit("length: 0.8", 'length: "0.8"'), 'length: "0.8"', ["robot.length", "string \"0.8\""]),
    ("type-length-empty.yaml", "a key with no value",
     edit("length: 0.8", "length:"), "  length:", ["robot.length", "null"]),
    ("type-robot-list.yaml", "robot given as a list",
     "name: x\nrobot: [0.8, 0.4]\n", "robot: [0.8, 0.4]", ["'robot'", "expected a map", "[0.8, 0.4]"]),
    ("type-center-scalar.yaml", "center given as one number",
     edit("center: [8.0, 2.0]}", "center: 8.0}"), "center: 8.0}",
     ["obstacles[0].center", "two numbers", "8.0"]),
    ("type-center-three.yaml", "center with three numbers",
     edit("center: [8.0, 2.0]}", "center: [8.0, 2.0, 1.0]}"), "center: [8.0, 2.0, 1.0]",
     ["obstacles[0].center", "[8.0, 2.0, 1.0]"]),
    ("type-bool-yes.yaml", "`yes` for a bool (YAML 1.1 ambiguity)",
     edit("stop_on_collision: false", "stop_on_collision: yes"), "stop_on_collision: yes",
     ["sim.stop_on_collision", "true or false", "yes"]),
    ("type-seed-negative.yaml", "a negative seed",
     edit("name: bad-example\n", "name: bad-example\nseed: -3\n"), "seed: -3", ["seed", "-3"]),
    ("type-seed-fraction.yaml", "a fractional seed",
     edit("name: bad-example\n", "name: bad-example\nseed: 1.5\n"), "seed: 1.5", ["seed", "1.5"]),
    ("type-obstacles-map.yaml", "obstacles given as a map",
     edit("obstacles:\n  - {name: Obs1, center: [8.0, 2.0]}\n", "obstacles:\n  Obs1: {center: [8.0, 2.0]}\n")
     .replace("  - name: Obs2\n    center: [10.0, 2.0]\n    motion: {trigger_distance: 2.0, velocity: -0.8, travel: 3.5}\n", ""),
     "  Obs1: {center", ["'obstacles'", "expected a list"]),
    ("type-name-list.yaml", "the scenario name given as a list",
     edit("name: bad-example", "name: [a, b]"), "name: [a, b]", ["'name'", "expected a string", "[a, b]"]),
    ("type-param-map.yaml", "a planner parameter whose value is a map",
     BASE + "planners:\n  cmpc:\n    horizon: {steps: 24}\n", "    horizon:",
     ["planners.cmpc.horizon", "a number, a list of numbers", "{steps: 24}"]),
    ("type-param-bad-planner-name.yaml", "a planner name with a space",
     BASE + "planners:\n  \"cm pc\":\n    horizon: 24\n", "    horizon: 24",
     ["planners.cm pc", "invalid planner name"]),
    # ---- NaN and infinity ----
    ("nan-length.yaml", "`.nan` as the robot length",
     edit("length: 0.8", "length: .nan"), "length: .nan", ["robot.length", "finite", ".nan"]),
    ("inf-velocity.yaml", "`.inf` as a mover's velocity",
     edit("velocity: -0.8", "velocity: -.inf"), "velocity: -.inf",
     ["obstacles[1].motion.velocity", "finite", "-.inf"]),
    ("nan-center.yaml", "`nan` inside an obstacle centre",
     edit("center: [8.0, 2.0]}", "center: [nan, 2.0]}"), "center: [nan, 2.0]",
     ["obstacles[0].center[0]", "finite", "nan"]),
    ("overflow-number.yaml", "1e999 (overflows a double)",
     edit("time_limit: 20", "time_limit: 1e999"), "time_limit: 1e999", ["sim.time_limit", "1e999"]),
    ("nan-param.yaml", "`.NaN` as a planner parameter",
     BASE + "planners:\n  \"*\":\n    w_guide: .NaN\n", "    w_guide: .NaN",
     ["planners.*.w_guide", "finite", ".NaN"]),
    # ---- negative, zero and absurd sizes and counts ----
    ("size-negative.yaml", "an obstacle of negative width",
     edit("{name: Obs1, center: [8.0, 2.0]}", "{name: Obs1, center: [8.0, 2.0], size: [-1.5, 1.5]}"),
     "size: [-1.5, 1.5]", ["obstacles[0].size[0]", "-1.5"]),
    ("size-zero-robot-width.yaml", "a robot of zero width",
     edit("width: 0.4", "width: 0"), "width: 0", ["robot.width", "in (0, 10000]", "got 0"]),
    ("size-absurd.yaml", "a 1e6 m obstacle",
     edit("{name: Obs1, center: [8.0, 2.0]}", "{name: Obs1, center: [8.0, 2.0], size: [1.5, 1e6]}"),
     "size: [1.5, 1e6]", ["obstacles[0].size[1]", "1e6"]),
    ("size-default-obstacle-zero.yaml", "a zero default obstacle size",
     BASE + "default_obstacle_size: [0, 1.5]\n", "default_obstacle_size:",
     ["default_obstacle_size[0]", "got 0"]),
    ("absurd-time-limit.yaml", "a time limit of 100000 s",
     edit("time_limit: 20", "time_limit: 100000"), "time_limit: 100000", ["sim.time_limit", "3600", "100000"]),
    ("absurd-physics-rate.yaml", "a physics rate of 1 MHz",
     edit("physics_rate: 100", "physics_rate: 1000000"), "physics_rate: 1000000",
     ["sim.physics_rate", "10000", "1000000"]),
    ("absurd-speed.yaml", "a max speed of 1000 m/s",
     edit("  v_ref: 1.8\n", "  v_ref: 1.8\n  max_speed: 1000\n"), "max_speed: 1000",
     ["robot.max_speed", "1000"]),
    ("absurd-coordinate.yaml", "a goal a million km away",
     edit("goal: {x: 20.0, y: 0.0}", "goal: {x: 1e9, y: 0.0}"), "goal: {x: 1e9", ["robot.goal.x", "1e9"]),
    ("reference-path-one-point.yaml", "a reference path of one point",
     BASE + "reference_path:\n  - [0, 0]\n", "  - [0, 0]", ["reference_path", "2 to 10000 points"]),
    ("reference-path-zero-length.yaml", "a reference path whose points coincide",
     BASE + "reference_path: [[1, 1], [1, 1]]\n", "reference_path:", ["reference_path", "zero length"]),
    ("angle-fov-zero.yaml", "a field of view of 0 degrees",
     edit("fov_deg: 120", "fov_deg: 0"), "fov_deg: 0", ["sensor.fov_deg", "(0, 360]", "got 0"]),
    ("angle-fov-over-360.yaml", "a field of view of 400 degrees",
     edit("fov_deg: 120", "fov_deg: 400"), "fov_deg: 400", ["sensor.fov_deg", "400"]),
    ("angle-steer-90.yaml", "a steering limit of 90 degrees (tan is infinite)",
     edit("  v_ref: 1.8\n", "  v_ref: 1.8\n  max_steer_deg: 90\n"), "max_steer_deg: 90",
     ["robot.max_steer_deg", "89", "got 90"]),
    ("wheelbase-longer-than-car.yaml", "a wheelbase longer than the car",
     edit("wheelbase: 0.5", "wheelbase: 1.2"), "wheelbase: 1.2", ["robot.wheelbase", "1.2"]),
    ("v-ref-above-max-speed.yaml", "a reference speed above the speed limit",
     edit("v_ref: 1.8", "v_ref: 3.0"), "v_ref: 3.0", ["robot.v_ref", "max_speed", "3.0"]),
    ("motion-zero-velocity.yaml", "a mover with velocity 0",
     edit("velocity: -0.8", "velocity: 0"), "velocity: 0", ["obstacles[1].motion.velocity", "non-zero"]),
    ("motion-negative-trigger.yaml", "a negative trigger distance",
     edit("trigger_distance: 2.0", "trigger_distance: -1"), "trigger_distance: -1",
     ["obstacles[1].motion.trigger_distance", "-1"]),
    ("obstacle-empty-name.yaml", "an obstacle named \"\"",
     edit("{name: Obs1,", '{name: "",'), '{name: "",', ["obstacles[0].name", "empty"]),
    # ---- rates ----
    ("rate-physics-zero.yaml", "a physics rate of 0",
     edit("physics_rate: 100", "physics_rate: 0"), "physics_rate: 0", ["sim.physics_rate", "got 0"]),
    ("rate-control-zero.yaml", "a control rate of 0",
     edit("control_rate: 10", "control_rate: 0"), "control_rate: 0", ["sim.control_rate", "got 0"]),
    ("rate-control-not-divisor.yaml", "physics 100 Hz, control 30 Hz (not an integer ratio)",
     edit("control_rate: 10", "control_rate: 30"), "control_rate: 30",
     ["sim.control_rate", "integer multiple", "30"]),
    ("rate-control-above-physics.yaml", "a control rate above the physics rate",
     edit("control_rate: 10", "control_rate: 200"), "control_rate: 200", ["sim.control_rate", "200"]),
    ("limit-control-steps.yaml", "an hour at a 1 kHz control rate (3.6 million control steps; limit 10^5)",
     edit("  physics_rate: 100\n  control_rate: 10\n  time_limit: 20",
          "  physics_rate: 1000\n  control_rate: 1000\n  time_limit: 3600"), "  time_limit: 3600",
     ["sim.time_limit", "control steps", "the limit is 100000"]),
    ("limit-physics-steps.yaml", "an hour at 10 kHz physics (36 million physics steps; limit 4 million)",
     edit("  physics_rate: 100\n  control_rate: 10\n  time_limit: 20",
          "  physics_rate: 10000\n  control_rate: 10\n  time_limit: 3600"), "  time_limit: 3600",
     ["sim.time_limit", "physics steps", "the limit is 4000000"]),
    # ---- cross-field rules ----
    ("start-inside-obstacle.yaml", "the start pose inside a block",
     edit("{name: Obs1, center: [8.0, 2.0]}", "{name: Obs1, center: [0.5, 0.0]}"), "  start:",
     ["robot.start", "overlaps obstacle 'Obs1'", "obstacles[0]"]),
    ("start-footprint-overlap.yaml", "start centre free but the 0.8 m footprint touches a block",
     edit("{name: Obs1, center: [8.0, 2.0]}", "{name: Obs1, center: [1.1, 0.0]}"), "  start:",
     ["robot.start", "overlaps obstacle 'Obs1'"]),
    ("goal-inside-obstacle.yaml", "the goal inside a block",
     edit("{name: Obs1, center: [8.0, 2.0]}", "{name: Obs1, center: [20.3, -0.2]}"), "  goal:",
     ["robot.goal", "inside obstacle 'Obs1'", "(20, 0)"]),
    ("goal-at-start.yaml", "the goal within goal_tolerance of the start",
     edit("goal: {x: 20.0, y: 0.0}", "goal: {x: 0.2, y: 0.0}"), "  goal:", ["robot.goal", "goal_tolerance"]),
    ("duplicate-obstacle-names.yaml", "two obstacles named Obs1",
     edit("  - name: Obs2\n", "  - name: Obs1\n"), "  - name: Obs1",
     ["obstacles[1].name", "duplicate obstacle name 'Obs1'", "obstacles[0]"]),
    # ---- nesting and size ----
    ("deep-nesting-lists.yaml", "a planner parameter nested 100 lists deep",
     BASE + "planners:\n  cmpc:\n    weights: " + "[" * 100 + "1" + "]" * 100 + "\n", "    weights:",
     ["nesting deeper than 64"]),
    ("deep-nesting-maps.yaml", "80 nested flow maps",
     BASE + "extra: " + "{a: " * 80 + "1" + "}" * 80 + "\n", "extra:", ["nesting deeper than 64"]),
    ("alias-bomb.yaml", "aliases that expand to a billion nodes (\"billion laughs\")",
     BASE + "".join(
         "l%d: &l%d [%s]\n" % (i, i, ", ".join(["1"] * 10 if i == 0 else ["*l%d" % (i - 1)] * 10))
         for i in range(9)), None, ["more than 1000000 YAML nodes"]),
]

# Files without expectation headers (their content cannot carry comments).
# ---- format 2 (shapes, motions, triggers, goal regions, expect) ----
BASE2 = """format: 2
name: bad-example-2
robot:
  start: {x: 0.0, y: 0.0, theta_deg: 0}
  goal: {x: 20.0, y: 0.0}
obstacles:
  - name: pillar
    center: [8.0, 2.0]
    shape: {kind: circle, radius: 0.5}
  - name: block
    center: [12.0, 2.5]
    shape: {kind: polygon, vertices: [[-1, -1], [1, -1], [1, 1], [-1, 1]]}
  - name: kerb
    shape: {kind: wall, thickness: 0.2, points: [[0, -2], [20, -2]]}
  - name: walker
    center: [14.0, 2.0]
    motion: {kind: velocity, velocity: [0, -0.8], duration: 4}
    trigger: {kind: time, time: 1.0}
  - name: cart
    motion: {kind: trajectory, times: [0, 2, 4], points: [[16, 3], [16, 1], [17, 1]]}
    trigger: go
triggers:
  go: {kind: region, center: [10, 0], size: [2, 2]}
expect: {collision: false, success: true}
"""


def edit2(old, new):
    assert old in BASE2, old
    return BASE2.replace(old, new, 1)


CASES += [
    ("f2-format-3.yaml", "format 2 file: a format number that does not exist",
     edit2("format: 2", "format: 3"), "format: 3", ["'format'", "3"]),
    ("f2-shape-kind-unknown.yaml", "format 2: an unknown shape kind",
     edit2("kind: circle", "kind: star"), "shape: {kind: star", ["obstacles[0].shape.kind", "unknown shape kind 'star'"]),
    ("f2-circle-radius-negative.yaml", "format 2: a circle of negative radius",
     edit2("radius: 0.5", "radius: -0.5"), "shape: {kind: circle, radius: -0.5", ["obstacles[0].shape.radius", "-0.5"]),
    ("f2-polygon-not-convex.yaml", "format 2: a polygon that is not convex",
     edit2("[[-1, -1], [1, -1], [1, 1], [-1, 1]]", "[[-1, -1], [1, -1], [0, -0.5], [1, 1], [-1, 1]]"),
     "shape: {kind: polygon", ["obstacles[1].shape.vertices", "convex"]),
    ("f2-polygon-two-vertices.yaml", "format 2: a polygon of two vertices",
     edit2("[[-1, -1], [1, -1], [1, 1], [-1, 1]]", "[[-1, -1], [1, -1]]"), "shape: {kind: polygon",
     ["obstacles[1].shape.vertices", "needs 3"]),
    ("f2-wall-zero-thickness.yaml", "format 2: a wall of zero thickness",
     edit2("thickness: 0.2", "thickness: 0"), "shape: {kind: wall", ["obstacles[2].shape.thickness", "0"]),
    ("f2-wall-repeated-point.yaml", "format 2: a wall with a segment of zero length",
     edit2("[[0, -2], [20, -2]]", "[[0, -2], [0, -2], [20, -2]]"), "shape: {kind: wall",
     ["obstacles[2].shape.points[1]", "zero length"]),
    ("f2-size-with-circle.yaml", "format 2: `size` given for a circle",
     edit2("    shape: {kind: circle, radius: 0.5}\n", "    shape: {kind: circle, radius: 0.5}\n    size: [1, 1]\n"),
     "    size: [1, 1]", ["obstacles[0].size", "for boxes"]),
    ("f2-motion-kind-unknown.yaml", "format 2: an unknown motion kind",
     edit2("kind: velocity", "kind: teleport"), "motion: {kind: teleport", ["obstacles[3].motion.kind", "teleport"]),
    ("f2-velocity-too-fast.yaml", "format 2: a constant velocity above the obstacle speed limit",
     edit2("velocity: [0, -0.8]", "velocity: [0, -80]"), "motion: {kind: velocity", ["obstacles[3].motion.velocity", "above the limit"]),
    ("f2-trajectory-times-start.yaml", "format 2: trajectory times that do not start at 0",
     edit2("times: [0, 2, 4]", "times: [1, 2, 4]"), "motion: {kind: trajectory", ["obstacles[4].motion.times", "start at 0"]),
    ("f2-trajectory-times-decrease.yaml", "format 2: trajectory times that decrease",
     edit2("times: [0, 2, 4]", "times: [0, 4, 2]"), "motion: {kind: trajectory", ["obstacles[4].motion.times", "increase"]),
    ("f2-trajectory-count-mismatch.yaml", "format 2: fewer points than times",
     edit2("points: [[16, 3], [16, 1], [17, 1]]", "points: [[16, 3], [16, 1]]"), "motion: {kind: trajectory",
     ["obstacles[4].motion.points", "one point per time"]),
    ("f2-trajectory-center-differs.yaml", "format 2: a trajectory mover whose center is not its first point",
     edit2("  - name: cart\n", "  - name: cart\n    center: [0, 9]\n"), "    center: [0, 9]",
     ["obstacles[4].center", "first point"]),
    ("f2-trigger-unknown-name.yaml", "format 2: a trigger name not under triggers:",
     edit2("trigger: go", "trigger: stop"), "trigger: stop", ["obstacles[4].trigger", "no trigger named 'stop'"]),
    ("f2-trigger-kind-unknown.yaml", "format 2: an unknown trigger kind",
     edit2("trigger: {kind: time, time: 1.0}", "trigger: {kind: sound}"), "trigger: {kind: sound}",
     ["obstacles[3].trigger.kind", "unknown trigger kind 'sound'"]),
    ("f2-trigger-time-negative.yaml", "format 2: a time trigger before the start",
     edit2("time: 1.0", "time: -1.0"), "trigger: {kind: time", ["obstacles[3].trigger.time", "-1.0"]),
    ("f2-trigger-on-static.yaml", "format 2: a trigger on an obstacle without a motion",
     edit2("    shape: {kind: circle, radius: 0.5}\n", "    shape: {kind: circle, radius: 0.5}\n    trigger: {kind: time, time: 1}\n"),
     "    trigger: {kind: time, time: 1}", ["obstacles[0].trigger", "needs a motion"]),
    ("f2-goal-two-forms.yaml", "format 2: a goal given as a point and a box",
     edit2("goal: {x: 20.0, y: 0.0}", "goal: {x: 20.0, y: 0.0, box: {center: [20, 0], size: [2, 2]}}"),
     "  goal: {x: 20.0", ["robot.goal", "exactly one of"]),
    ("f2-goal-heading-alone.yaml", "format 2: a goal heading without its tolerance",
     edit2("goal: {x: 20.0, y: 0.0}", "goal: {x: 20.0, y: 0.0, heading_deg: 90}"), "  goal: {x: 20.0",
     ["robot.goal", "go together"]),
    ("f2-goal-in-circle.yaml", "format 2: the goal inside a circle obstacle",
     edit2("goal: {x: 20.0, y: 0.0}", "goal: {x: 8.2, y: 2.1}"), "  goal: {x: 8.2", ["robot.goal", "inside obstacle 'pillar'"]),
    ("f2-start-on-wall.yaml", "format 2: the start footprint on a wall",
     edit2("[[0, -2], [20, -2]]", "[[-5, 0.1], [20, 0.1]]"), "  start: {x: 0.0", ["robot.start", "overlaps obstacle 'kerb'"]),
    ("f2-expect-not-bool.yaml", "format 2: an expect value that is not true/false",
     edit2("collision: false", "collision: maybe"), "expect: {collision: maybe", ["expect.collision", "maybe"]),
    ("f2-visibility-unknown.yaml", "format 2: an unknown visibility rule",
     edit2("obstacles:\n", "sensor: {visibility: edges}\nobstacles:\n"), "sensor: {visibility: edges}",
     ["sensor.visibility", "edges"]),
    ("f2-start-speed-too-fast.yaml", "format 2: a start speed above max_speed",
     edit2("start: {x: 0.0, y: 0.0, theta_deg: 0}", "start: {x: 0.0, y: 0.0, theta_deg: 0, speed: 9}"),
     "  start: {x: 0.0", ["robot.start.speed", "9"]),
    ("f2-start-speed-text.yaml", "format 2: a start speed that is not a number",
     edit2("start: {x: 0.0, y: 0.0, theta_deg: 0}", "start: {x: 0.0, y: 0.0, theta_deg: 0, speed: fast}"),
     "  start: {x: 0.0", ["robot.start.speed", "fast"]),
    ("f2-start-speed-in-format-1.yaml", "a format 2 key (start.speed) in a format 1 file",
     edit("start: {x: 0.0, y: 0.0, theta_deg: 0}", "start: {x: 0.0, y: 0.0, theta_deg: 0, speed: 1}"),
     "  start: {x: 0.0", ["robot.start", "speed"]),
    ("f2-profile-scale-negative.yaml", "format 2: a speed profile with a negative scale",
     edit2("duration: 4}", "duration: 4, profile: {times: [0, 1], scale: [1, -0.5]}}"),
     "    motion: {kind: velocity", ["obstacles[3].motion.profile.scale[1]", "-0.5"]),
    ("f2-profile-times-start.yaml", "format 2: a speed profile that does not start at 0",
     edit2("duration: 4}", "duration: 4, profile: {times: [1, 2], scale: [1, 0]}}"),
     "    motion: {kind: velocity", ["obstacles[3].motion.profile.times", "start at 0"]),
    ("f2-profile-count-mismatch.yaml", "format 2: a speed profile with more times than scales",
     edit2("duration: 4}", "duration: 4, profile: {times: [0, 1, 2], scale: [1, 0]}}"),
     "    motion: {kind: velocity", ["obstacles[3].motion.profile.scale", "one scale per time"]),
    ("f2-profile-too-fast.yaml", "format 2: a speed profile that makes the mover too fast",
     edit2("velocity: [0, -0.8], duration: 4}", "velocity: [0, -8], duration: 4, profile: {times: [0, 1], scale: [1, 10]}}"),
     "    motion: {kind: velocity", ["obstacles[3].motion.profile.scale", "above the limit"]),
    ("f2-pause-zero.yaml", "format 2: a pause of no duration",
     edit2("duration: 4}", "duration: 4, pause: {at: 1, duration: 0}}"),
     "    motion: {kind: velocity", ["obstacles[3].motion.pause.duration", "> 0"]),
    ("f2-pause-and-profile.yaml", "format 2: both a pause and a speed profile",
     edit2("duration: 4}", "duration: 4, pause: {at: 1, duration: 1}, profile: {times: [0], scale: [1]}}"),
     "    motion: {kind: velocity", ["obstacles[3].motion.profile", "not both"]),
    ("f2-key-in-format-1.yaml", "a format 2 key (shape) in a format 1 file",
     edit("- {name: Obs1, center: [8.0, 2.0]}", "- {name: Obs1, center: [8.0, 2.0], shape: {kind: circle, radius: 1}}"),
     "  - {name: Obs1", ["obstacles[0]", "shape"]),
]

RAW = [
    ("empty.yaml", "an empty file (0 bytes)", b""),
    ("binary-png.yaml", "binary content (a PNG signature and bytes)",
     b"\x89PNG\r\n\x1a\n\x00\x00\x00\rIHDR\x00\x00\x00\x10" + bytes(range(256))),
    ("binary-nul.yaml", "a text file with a NUL byte in line 3",
     b"name: x\nrobot:\n  length: 0.8\x00\n"),
    ("invalid-utf8.yaml", "a Latin-1 byte (invalid UTF-8) in a name",
     b"name: caf\xe9\nrobot: {}\n"),
]

# Made by the unit test at run time (too big to commit, or not a file).
RUNTIME = [
    ("(generated) a 17 MiB file", "larger than the 16 MiB input limit"),
    ("(generated) 10001 obstacles", "more obstacles than the limit of 10000"),
    ("(this folder) tests/data/bad/", "a directory instead of a file"),
    ("(generated) a path that does not exist", "a missing file"),
]


# ---- suites (files in suites/; `occnav validate` and `occnav sweep` must reject each) ----
# A small valid suite; each case edits it. Scenario paths are relative to suites/.
BASE_SUITE = """name: bad-suite
planners: [tracker]
scenarios:
  - file: ../../../../scenarios/corridor.yaml
seeds: [1, 2]
grid:
  planner.lookahead: [1.0, 2.0]
wall_clock_limit: 60
"""


def sedit(old, new):
    assert old in BASE_SUITE, old
    return BASE_SUITE.replace(old, new, 1)


def nested_suite(depth):
    return sedit("wall_clock_limit: 60\n", "wall_clock_limit: " + "[" * depth + "1" + "]" * depth + "\n")


# (file name, what it tests, body, text whose first line is the expected error line or None,
#  expected substrings)
SUITE_CASES = [
    ("suite-syntax-unclosed-flow.yaml", "unclosed flow sequence in `planners`",
     sedit("planners: [tracker]", "planners: [tracker"), None, ["YAML syntax error"]),
    ("suite-syntax-tab-indent.yaml", "a tab in the indentation",
     sedit("  planner.lookahead", "\tplanner.lookahead"), "\tplanner.lookahead", ["tab character"]),
    ("suite-misspelled-key-seeds.yaml", "`seed` for `seeds` (suggestion)",
     sedit("seeds: [1, 2]", "seed: [1, 2]"), "seed: [1, 2]", ["unknown key 'seed'", "did you mean 'seeds'"]),
    ("suite-unknown-key.yaml", "an unknown top-level key",
     BASE_SUITE + "threads: 4\n", "threads: 4", ["unknown key 'threads'"]),
    ("suite-missing-name.yaml", "no `name`",
     sedit("name: bad-suite\n", ""), None, ["name"]),
    ("suite-type-planners-scalar.yaml", "planners given as one string, not a list",
     sedit("planners: [tracker]", "planners: tracker"), "planners: tracker", ["planners"]),
    ("suite-type-seeds-word.yaml", "a word for the seeds",
     sedit("seeds: [1, 2]", "seeds: many"), "seeds: many", ["many"]),
    ("suite-type-seed-negative.yaml", "a negative seed",
     sedit("seeds: [1, 2]", "seeds: [1, -2]"), "seeds: [1, -2]", ["-2"]),
    ("suite-type-grid-scalar.yaml", "grid values given as a scalar",
     sedit("planner.lookahead: [1.0, 2.0]", "planner.lookahead: 1.0"), "planner.lookahead: 1.0",
     ["grid values must be a list"]),
    ("suite-empty-planners.yaml", "an empty planner list",
     sedit("planners: [tracker]", "planners: []"), "planners: []", ["planners"]),
    ("suite-empty-scenarios.yaml", "an empty scenario list",
     sedit("scenarios:\n  - file: ../../../../scenarios/corridor.yaml", "scenarios: []"), "scenarios: []",
     ["scenarios"]),
    ("suite-unknown-planner.yaml", "a planner that is not registered",
     sedit("planners: [tracker]", "planners: [tracker, rrt-star]"), None, ["rrt-star"]),
    ("suite-duplicate-planner.yaml", "the same planner twice",
     sedit("planners: [tracker]", "planners: [tracker, tracker]"), "planners: [tracker, tracker]",
     ["listed twice"]),
    ("suite-seed-range-reversed.yaml", "a seed range that ends before it starts",
     sedit("seeds: [1, 2]", "seeds: {from: 10, to: 1}"), "seeds: {from: 10, to: 1}", ["before it starts"]),
    ("suite-seed-range-huge.yaml", "a billion seeds",
     sedit("seeds: [1, 2]", "seeds: {from: 1, to: 1000000000}"), "seeds: {from: 1", ["exceeds the limit"]),
    ("suite-seeds-repeat.yaml", "a seed listed twice",
     sedit("seeds: [1, 2]", "seeds: [1, 2, 1]"), "seeds: [1, 2, 1]", ["repeat"]),
    ("suite-grid-key-no-prefix.yaml", "a grid key without `planner.`",
     sedit("  planner.lookahead:", "  lookahead:"), "  lookahead:", ["planner.KEY"]),
    ("suite-grid-unknown-param.yaml", "a grid over a parameter the planner does not have",
     sedit("planner.lookahead", "planner.lookahed"), None, ["lookahed"]),
    ("suite-grid-too-many-values.yaml", "a grid axis of 1001 values (limit 1000)",
     sedit("[1.0, 2.0]", "[" + ", ".join("%d" % (i + 1) for i in range(1001)) + "]"), "  planner.lookahead:",
     ["1000"]),
    ("suite-grid-too-many-keys.yaml", "nine grid keys (limit 8)",
     sedit("  planner.lookahead: [1.0, 2.0]\n",
           "".join("  planner.k%d: [1, 2]\n" % i for i in range(9))), "  planner.k0:", ["limit is 8"]),
    ("suite-too-many-cases.yaml", "100000 generated scenes x 100000 seeds x 200 grid points (limit 10^12 cases)",
     sedit("  - file: ../../../../scenarios/corridor.yaml",
           "  - generate: {family: corridor, count: 100000}").replace("seeds: [1, 2]", "seeds: {from: 1, to: 100000}")
     .replace("planner.lookahead: [1.0, 2.0]",
              "planner.lookahead: [" + ", ".join("%.2f" % (1 + 0.01 * i) for i in range(200)) + "]"),
     None, ["cases; the limit is"]),
    ("suite-generate-count-huge.yaml", "a generator asked for 10^9 scenes",
     sedit("  - file: ../../../../scenarios/corridor.yaml", "  - generate: {family: corridor, count: 1000000000}"),
     "  - generate:", ["count"]),
    ("suite-generate-unknown-family.yaml", "an unknown generator family",
     sedit("  - file: ../../../../scenarios/corridor.yaml", "  - generate: {family: maze, count: 2}"),
     "  - generate:", ["unknown generator family", "maze"]),
    ("suite-generate-bad-param.yaml", "a generator parameter out of range",
     sedit("  - file: ../../../../scenarios/corridor.yaml", "  - generate: {count: 2, params: {length: 1e9}}"),
     None, ["length"]),
    ("suite-generate-too-dense.yaml", "a generated field so large and dense that placing it would take minutes",
     sedit("  - file: ../../../../scenarios/corridor.yaml",
           "  - generate: {family: corridor, count: 1, params: {length: 500, width: 50, density: 0.6}}"),
     "  - generate:", ["placement tests"]),
    ("suite-generate-crossing-too-many-pairs.yaml", "more occluder/mover pairs than the route has room for",
     sedit("  - file: ../../../../scenarios/corridor.yaml",
           "  - generate: {family: crossing, count: 1, params: {length: 36, pairs: 6}}"),
     None, ["no room for 6 pairs"]),
    ("suite-nan-wall-clock.yaml", "`.nan` as the wall-clock limit",
     sedit("wall_clock_limit: 60", "wall_clock_limit: .nan"), "wall_clock_limit: .nan", ["wall_clock_limit"]),
    ("suite-negative-wall-clock.yaml", "a negative wall-clock limit",
     sedit("wall_clock_limit: 60", "wall_clock_limit: -5"), "wall_clock_limit: -5", ["-5"]),
    ("suite-nan-grid-value.yaml", "`.nan` as a grid value",
     sedit("[1.0, 2.0]", "[1.0, .nan]"), None, ["lookahead"]),
    ("suite-planner-params-unknown.yaml", "a misspelled fixed planner parameter",
     BASE_SUITE + "planner_params:\n  tracker: {lookahed: 2.0}\n", None, ["lookahed"]),
    ("suite-missing-scenario-file.yaml", "a scenario file that does not exist",
     sedit("../../../../scenarios/corridor.yaml", "no-such-scenario.yaml"), "  - file:",
     ["no-such-scenario.yaml"]),
    ("suite-scenario-is-directory.yaml", "a folder where a scenario file belongs",
     sedit("../../../../scenarios/corridor.yaml", ".."), "  - file:", ["directory"]),
    ("suite-scenario-is-bad.yaml", "a scenario file that is itself bad (its error names that file)",
     sedit("../../../../scenarios/corridor.yaml", "../nan-center.yaml"), "  - file:", ["nan-center.yaml"]),
    ("suite-scenario-entry-both.yaml", "a scenario entry with both `file` and `generate`",
     sedit("  - file: ../../../../scenarios/corridor.yaml",
           "  - {file: ../../../../scenarios/corridor.yaml, generate: {count: 1}}"), "  - {file:", ["not both"]),
    ("suite-deep-nesting.yaml", "a value nested 100 lists deep",
     nested_suite(100), "wall_clock_limit:", ["deep"]),
    ("suite-fuzz-stray-comma.yaml", "the fuzzer's hang: a stray ',' line after a comment (yaml-cpp looped forever)",
     "# The paper's Table II: CMPC with consens}s segment lengths T_first_seed: 0\n , 7, 20]\n"
     "wall_clock_limit: 300\n", " , 7, 20]", ["YAML syntax error"]),
    ("suite-top-level-list.yaml", "a list of suites rather than a suite",
     "- name: a\n  planners: [tracker]\n  scenarios: [x.yaml]\n", None, ["expected a map"]),
]

SUITE_RAW = [
    ("suite-binary.yaml", "binary content after a suite's first line",
     b"name: bin\nplanners: [tracker]\n\x00\x01\x02\xff\xfe scenarios: []\n"),
    ("suite-empty.yaml", "an empty file (0 bytes)", b""),
]


def write_case(path, what, body, line_text, texts, kind):
    header = ["# Bad %s: %s." % (kind, what)]
    if line_text is not None:
        header_len = len(header) + 1 + len(texts)
        idx = [i for i, l in enumerate(body.split("\n")) if l.startswith(line_text) or line_text in l]
        assert idx, (path, line_text)
        header.append("# expect-line: %d" % (header_len + idx[0] + 1))
    else:
        header_len = len(header) + len(texts)
    header += ["# expect-text: %s" % t for t in texts]
    assert len(header) == header_len, path
    with open(path, "w", newline="\n") as f:
        f.write("\n".join(header) + "\n" + body)


def main():
    for old in os.listdir(HERE):
        if old.endswith(".yaml"):
            os.remove(os.path.join(HERE, old))
    for name, what, body, line_text, texts in CASES:
        header = ["# Bad scenario: %s." % what]
        if line_text is not None:
            header_len = len(header) + 1 + len(texts)
            idx = [i for i, l in enumerate(body.split("\n")) if l.startswith(line_text) or line_text in l]
            assert idx, (name, line_text)
            header.append("# expect-line: %d" % (header_len + idx[0] + 1))
        else:
            header_len = len(header) + len(texts)
        header += ["# expect-text: %s" % t for t in texts]
        assert len(header) == header_len, name
        with open(os.path.join(HERE, name), "w", newline="\n") as f:
            f.write("\n".join(header) + "\n" + body)
    for name, what, data in RAW:
        with open(os.path.join(HERE, name), "wb") as f:
            f.write(data)
    suites = os.path.join(HERE, "suites")
    os.makedirs(suites, exist_ok=True)
    for old in os.listdir(suites):
        if old.endswith(".yaml"):
            os.remove(os.path.join(suites, old))
    for name, what, body, line_text, texts in SUITE_CASES:
        write_case(os.path.join(suites, name), what, body, line_text, texts, "suite")
    for name, what, data in SUITE_RAW:
        with open(os.path.join(suites, name), "wb") as f:
            f.write(data)
    with open(os.path.join(HERE, "README.md"), "w") as f:
        f.write("# Bad-input corpus: scenario files occnav must reject\n\n")
        f.write("Every `.yaml` file here is a malformed scenario. Loading it (`load_scenario_file`,\n"
                "`occnav validate`, `occnav run`) must fail with an input error (exit code 2) that names\n"
                "the file, and where the error has one, the line, the key path and the offending value,\n"
                "within a second. `tests/unit/scenario/bad_corpus_test.cpp` loads each one; files with\n"
                "`# expect-line:` / `# expect-text:` header comments also have their message checked.\n\n"
                "The files are written by `make_corpus.py` (edit it, then run `python3 make_corpus.py`).\n\n")
        f.write("| file | what it tests |\n|---|---|\n")
        for name, what, *_ in CASES:
            f.write("| `%s` | %s |\n" % (name, what.replace("|", "\\|")))
        for name, what, _ in RAW:
            f.write("| `%s` | %s |\n" % (name, what))
        for name, what in RUNTIME:
            f.write("| %s | %s |\n" % (name, what))
        f.write("\n%d files here plus %d cases generated by the test.\n" % (len(CASES) + len(RAW), len(RUNTIME)))
        f.write("\n## Suites (`suites/`)\n\n"
                "Every `.yaml` file in `suites/` is a malformed suite. `occnav validate` (which reads a file\n"
                "whose top level has both `planners:` and `scenarios:` as a suite) and\n"
                "`occnav sweep FILE --out DIR` must reject it with exit code 2, a message naming the file (and\n"
                "the line where there is one), nothing written to DIR, within a second. The same header comments\n"
                "give the expected line and text. `tests/unit/cli/bad_input_cli_test.cpp` runs both commands on\n"
                "every scenario and suite file here, on this folder, on a missing file and on a 17 MiB file it\n"
                "writes at run time.\n\n")
        f.write("| file | what it tests |\n|---|---|\n")
        for name, what, *_ in SUITE_CASES:
            f.write("| `suites/%s` | %s |\n" % (name, what.replace("|", "\\|")))
        for name, what, _ in SUITE_RAW:
            f.write("| `suites/%s` | %s |\n" % (name, what))
        f.write("\n%d suite files.\n" % (len(SUITE_CASES) + len(SUITE_RAW)))


if __name__ == "__main__":
    main()
