# expect: key 'robots.solo.controller.again': the value contains itself (an alias inside the anchor it names)
# line: 8
# The fuzzer's scenario-crash-e8d8cfe3: an alias inside the anchor it names made the key check
# recurse until the stack overflowed.
robots:
  solo:
    start: [0, 0, 0]
    controller: &c {type: leader, again: *c}
