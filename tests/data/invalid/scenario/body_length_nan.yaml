# expect: key 'robots.solo.body.length': must be finite
# line: 6
robots:
  solo:
    start: [0, 0, 0]
    body: {length: .nan}
    path: {type: line}
    controller: {type: leader}
