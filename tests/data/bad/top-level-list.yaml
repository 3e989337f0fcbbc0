# Bad scenario: the document is a list, not a map.
# expect-line: 4
# expect-text: expected a map
- name: x
- robot: {}
