# Bad scenario: robot given as a list.
# expect-line: 7
# expect-text: 'robot'
# expect-text: expected a map
# expect-text: [0.8, 0.4]
name: x
robot: [0.8, 0.4]
