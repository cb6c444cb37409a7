a: &x [*x]
{ unbalanced: [
