name: tidy_up
kind: skill
params: [{name: room, type: room}
tree: {type: sequence, children: [
  this is: not: yaml
