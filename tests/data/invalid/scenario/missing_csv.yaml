# expect: key 'robots.solo.path.file': path file not found
# line: 8
robots:
  solo:
    start: [0, 0, 0]
    path:
      type: csv
      file: no_such_path.csv
    controller:
      type: giovanni
