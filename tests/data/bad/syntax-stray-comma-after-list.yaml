# Bad scenario: a stray ',' after a top-level list (looped forever; fuzzing).
# expect-line: 5
# expect-text: more than one YAML document
- a
, b
