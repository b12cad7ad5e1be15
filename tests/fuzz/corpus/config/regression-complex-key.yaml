robot:
  ? [a, b]
  : 2
