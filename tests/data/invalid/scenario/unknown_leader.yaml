# expect: key 'robots.solo.leader': unknown leader 'lead' (did you mean 'leda'?)
# line: 5
robots:
  solo:
    leader: lead
    start: [0, 0, 0]
    path: {type: line}
    controller: {type: giovanni}
  leda:
    start: [2, 0, 0]
    path: {type: line}
    controller: {type: giovanni}
