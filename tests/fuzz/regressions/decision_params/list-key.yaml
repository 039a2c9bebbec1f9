[a, b]: 1
belief: {[c]: 2}
