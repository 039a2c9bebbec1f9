{a: 1}: 2
table: {[x]: 1}
