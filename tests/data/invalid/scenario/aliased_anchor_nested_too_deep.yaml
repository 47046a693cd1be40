# expect: key 'c[0][0][0][0][0][0][0][0][0][0][0][0][0][0][0][0][0][0][0][0][0][0][0][0][0][0][0][0][0][0][0][0][0][0][0][0][0][0][0][0][0][0][0][0][0][0][0][0][0][0][0][0][0][0][0][0][0][0][0][0][0][0][0]': nested more than 64 levels deep
# line: 10
# An anchor 41 levels deep is fine at the top (b) and too deep 30 levels down (c): each is
# checked once, and a reuse that would cross a bound is walked again.
robots:
  solo:
    start: [0, 0, 0]
    path: {type: line}
    controller: {type: leader}
a: &a [[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]
b: *a
c: [[[[[[[[[[[[[[[[[[[[[[[[[[[[[[*a]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]
