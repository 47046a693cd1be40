# expect: key 'robots.solo': expected a map, got '5'
# line: 4
robots:
  solo: 5
