# Bad suite: the fuzzer's hang: a stray ',' line after a comment (yaml-cpp looped forever).
# expect-line: 5
# expect-text: YAML syntax error
# The paper's Table II: CMPC with consens}s segment lengths T_first_seed: 0
 , 7, 20]
wall_clock_limit: 300
