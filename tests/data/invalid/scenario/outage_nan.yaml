# expect: key 'network.outages'
# line: 3
network: {outages: [[.nan, 1]]}
robots:
  solo:
    start: [0, 0, 0]
    path: {type: line}
    controller: {type: leader}
