# expect: key 'robots.solo.path.file'
# line: 6
robots:
  solo:
    start: [0, 0, 0]
    path: {type: csv, file: .}
    controller: {type: giovanni}
