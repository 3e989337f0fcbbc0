# Bad scenario: the document is a plain string.
# expect-line: 5
# expect-text: expected a map
# expect-text: just some text
just some text
