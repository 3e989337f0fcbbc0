# Bad suite: a list of suites rather than a suite.
# expect-text: expected a map
- name: a
  planners: [tracker]
  scenarios: [x.yaml]
