# Bad scenario: a file of comments only (no document).
# expect-text: empty
# nothing here
# still nothing
