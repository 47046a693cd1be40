# expect: key 'network.outages': an outage must end within 1e7 s
# line: 3
network: {outages: [[0, .inf]]}
robots:
  solo:
    start: [0, 0, 0]
    path: {type: line}
    controller: {type: leader}
