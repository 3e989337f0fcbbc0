# Bad scenario: a stray ',' where the document starts (yaml-cpp's LoadAll looped forever; fuzzing).
# expect-line: 5
# expect-text: YAML syntax error
# expect-text: stray ','
, 7, 20]
name: x
