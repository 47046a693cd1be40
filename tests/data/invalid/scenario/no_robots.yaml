# expect: a scenario needs at least one robot
# line: 0
duration: 5
