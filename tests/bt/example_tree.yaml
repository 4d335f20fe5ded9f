type: sequence
children:
  - type: fallback
    children:
      - {type: condition, name: is_open, args: {target: bedroom_door}}
      - {type: action, name: open, args: {target: bedroom_door}}
  - {type: action, name: go_to, args: {target: bedroom}}
  - type: parallel
    success_threshold: 1
    children:
      - {type: action, name: look_for, args: {object: phone}}
      - {type: action, name: say, args: {text: searching}}
  - type: repeat
    times: 2
    children: [{type: subtree, name: find, args: {object: keys}}]
