# expect: key 'robots': expected a map, got a list
# line: 3
robots: [a, b]
