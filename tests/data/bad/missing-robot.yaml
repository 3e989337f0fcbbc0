# Bad scenario: no `robot` section.
# expect-text: missing required key 'robot'
name: x
sim: {physics_rate: 100, control_rate: 10}
