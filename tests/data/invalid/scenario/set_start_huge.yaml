# expect: --set: key 'robots.solo.start': out of range
# args: validate {file} --set robots.solo.start=[1e300,0,0]
robots:
  solo:
    start: [0, 0, 0]
    path: {type: line}
    controller: {type: leader}
