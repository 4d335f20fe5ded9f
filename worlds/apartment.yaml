# The default world: a 14 m x 10 m apartment seen from above (x to the east, y to the north,
# metres). Ids are fixed: instructions, tests and transcripts name them.
#
#   y=10 +-----------+-----------------------------+
#        |  kitchen  ^ archway    living_room       |
#   6.5  +--door-----+--------door------------------+
#        |                 hallway           dock   |
#   4    +-----door--------+----------door----------+
#        |     bedroom     |        bathroom        |
#   y=0  +-----------------+------------------------+
#       x=0               x=8                      x=14
#
# Rects are [x0, y0, x1, y1]; segments [x0, y0, x1, y1]; `front` is the side of a piece of
# furniture the robot approaches it from. Objects `on` furniture are spread along its front
# edge unless they give `pos`; objects `in` a container sit inside it; an object with only
# `room` and `pos` lies on the floor. `known: false` = the robot does not know where it is.
name: apartment
size: [14, 10]

robot:
  start: charging_dock      # starts in front of the dock, battery full, gripper empty
  radius: 0.25
  battery: 100
  speed: 1.0                # m/s

rooms:
  - id: kitchen
    name: kitchen
    aliases: [the kitchen, cookhouse, kitchenette]
    rect: [0, 6.5, 5, 10]
    centre: [2.6, 7.1]
  - id: living_room
    name: living room
    aliases: [lounge, sitting room, front room, family room, livingroom]
    rect: [5, 6.5, 14, 10]
    centre: [8.4, 8.2]
  - id: hallway
    name: hallway
    aliases: [hall, corridor, entrance, entryway, hallway area]
    rect: [0, 4, 14, 6.5]
    centre: [4.0, 5.6]
  - id: bedroom
    name: bedroom
    aliases: [bed room, my bedroom, sleeping room]
    rect: [0, 0, 8, 4]
    centre: [4.5, 2.0]
  - id: bathroom
    name: bathroom
    aliases: [bath room, washroom, restroom, toilet, loo]
    rect: [8, 0, 14, 4]
    centre: [10.8, 2.2]

walls:
  # outer walls
  - [0, 0, 14, 0]
  - [14, 0, 14, 10]
  - [0, 10, 14, 10]
  - [0, 0, 0, 10]
  # kitchen | living room above, hallway below (gaps: kitchen_door, living_room_door)
  - [0, 6.5, 1.9, 6.5]
  - [3.1, 6.5, 8.9, 6.5]
  - [10.1, 6.5, 14, 6.5]
  # kitchen | living room (gap: the archway)
  - [5, 6.5, 5, 7.5]
  - [5, 9.0, 5, 10]
  # hallway above, bedroom | bathroom below (gaps: bedroom_door, bathroom_door)
  - [0, 4, 4.9, 4]
  - [6.1, 4, 10.9, 4]
  - [12.1, 4, 14, 4]
  # bedroom | bathroom
  - [8, 0, 8, 4]

doors:
  - id: kitchen_door
    name: kitchen door
    aliases: [door to the kitchen, the kitchen's door]
    between: [hallway, kitchen]
    segment: [1.9, 6.5, 3.1, 6.5]
    open: true
  - id: living_room_door
    name: living room door
    aliases: [door to the living room, lounge door]
    between: [hallway, living_room]
    segment: [8.9, 6.5, 10.1, 6.5]
    open: true
  - id: bedroom_door
    name: bedroom door
    aliases: [door to the bedroom, the bedroom's door]
    between: [hallway, bedroom]
    segment: [4.9, 4, 6.1, 4]
    open: false
  - id: bathroom_door
    name: bathroom door
    aliases: [door to the bathroom, the bathroom's door, toilet door]
    between: [hallway, bathroom]
    segment: [10.9, 4, 12.1, 4]
    open: false

openings:  # doorless gaps
  - id: archway
    between: [kitchen, living_room]
    segment: [5, 7.5, 5, 9.0]

furniture:
  # kitchen
  - id: fridge
    name: fridge
    aliases: [refrigerator, fridge freezer, icebox]
    categories: [container]
    room: kitchen
    rect: [0.1, 9.2, 1.0, 9.9]
    front: south
    open: false
  - id: stove
    name: stove
    aliases: [cooker, hob, oven, cooktop, range]
    categories: [device]
    room: kitchen
    rect: [1.2, 9.3, 2.0, 9.9]
    front: south
    "on": false
  - id: sink
    name: sink
    aliases: [kitchen sink, basin]
    room: kitchen
    rect: [2.2, 9.3, 3.0, 9.9]
    front: south
  - id: counter
    name: counter
    aliases: [kitchen counter, countertop, worktop, bench]
    room: kitchen
    rect: [3.2, 9.3, 4.9, 9.9]
    front: south
  - id: kitchen_table
    name: kitchen table
    aliases: [table, dining table, kitchen desk]
    room: kitchen
    rect: [2.0, 7.6, 3.4, 8.4]
    front: east
  - id: microwave
    name: microwave
    aliases: [microwave oven, micro]
    categories: [container, device]
    room: kitchen
    rect: [0.1, 7.0, 0.7, 7.8]
    front: east
    open: false
    "on": false
  # living room
  - id: couch
    name: couch
    aliases: [sofa, settee, the couch]
    room: living_room
    rect: [9.5, 9.0, 12.0, 9.9]
    front: south
  - id: coffee_table
    name: coffee table
    aliases: [table, low table, living room table]
    room: living_room
    rect: [10.0, 7.5, 11.5, 8.1]
    front: west
  - id: tv
    name: tv
    aliases: [television, telly, tv set, the tv, screen]
    categories: [device]
    room: living_room
    rect: [13.6, 7.5, 13.9, 8.7]
    front: west
    "on": false
  - id: shelf
    name: shelf
    aliases: [bookshelf, bookcase, shelves]
    room: living_room
    rect: [5.1, 9.3, 6.5, 9.9]
    front: south
  - id: desk
    name: desk
    aliases: [writing desk, work desk, office desk]
    room: living_room
    rect: [6.0, 6.6, 7.4, 7.2]
    front: north
  # bedroom
  - id: bed
    name: bed
    aliases: [my bed, the bed]
    room: bedroom
    rect: [0.1, 0.1, 2.1, 2.6]
    front: east
  - id: nightstand
    name: nightstand
    aliases: [bedside table, night table, nightstand table]
    room: bedroom
    rect: [0.1, 2.8, 0.6, 3.4]
    front: east
  - id: wardrobe
    name: wardrobe
    aliases: [closet, cupboard, armoire, clothes cupboard]
    categories: [container]
    room: bedroom
    rect: [6.0, 0.1, 7.9, 0.7]
    front: north
    open: false
  # bathroom
  - id: bathtub
    name: bathtub
    aliases: [bath, tub, bath tub]
    room: bathroom
    rect: [12.0, 0.1, 13.9, 1.1]
    front: north
  - id: bathroom_sink
    name: bathroom sink
    aliases: [washbasin, wash basin, basin, bathroom basin]
    room: bathroom
    rect: [8.1, 2.8, 8.7, 3.6]
    front: east
  - id: bathroom_cabinet
    name: bathroom cabinet
    aliases: [medicine cabinet, cabinet, bathroom cupboard]
    categories: [container]
    room: bathroom
    rect: [8.1, 0.1, 9.0, 0.6]
    front: north
    open: false
  # hallway
  - id: shoe_rack
    name: shoe rack
    aliases: [shoe shelf, shoe cabinet, rack]
    room: hallway
    rect: [0.1, 5.6, 0.5, 6.4]
    front: east
  - id: charging_dock
    name: charging dock
    categories: [dock]
    aliases: [dock, charger, charging station, base, home base, home, your dock, your base]
    room: hallway
    rect: [12.9, 4.05, 13.7, 4.3]
    front: north

objects:
  - id: red_mug
    name: red mug
    aliases: [mug, red cup, coffee mug, the red one]
    colour: red
    "on": counter
  - id: cup
    name: cup
    aliases: [teacup, glass, white cup, drinking cup]
    "on": counter
  - id: bowl
    name: bowl
    aliases: [dish, cereal bowl, soup bowl]
    "on": counter
  - id: blue_mug
    name: blue mug
    aliases: [mug, blue cup, the blue one, tea mug]
    colour: blue
    "on": kitchen_table
  - id: spoon
    name: spoon
    aliases: [teaspoon, tablespoon, cutlery]
    "on": kitchen_table
  - id: plate
    name: plate
    aliases: [dish, dinner plate, saucer]
    "on": kitchen_table
  - id: pot
    name: pot
    aliases: [saucepan, pan, cooking pot]
    "on": stove
  - id: apple
    name: apple
    aliases: [fruit, red apple, green apple, snack]
    "in": fridge
  - id: book
    name: book
    aliases: [novel, my book, paperback, reading book]
    "on": shelf
  - id: remote
    name: remote
    aliases: [remote control, tv remote, controller, clicker, zapper]
    "on": couch
  - id: pillow
    name: pillow
    aliases: [cushion, throw pillow]
    "on": couch
  - id: keys
    name: keys
    aliases: [key, my keys, house keys, keyring, car keys]
    "on": shoe_rack
  - id: towel
    name: towel
    aliases: [bath towel, hand towel]
    room: bathroom
    pos: [10.4, 1.8]
  - id: phone
    name: phone
    aliases: [cell phone, my phone, mobile, mobile phone, smartphone, cellphone]
    "on": bed
    known: false

obstacles:  # dynamic and heavy: the robot cannot push them, only drive around them
  - id: box
    name: box
    aliases: [cardboard box, carton, package, parcel, crate]
    room: hallway
    centre: [6.7, 4.6]    # across the straight way from the dock to the bedroom door
    size: [0.8, 0.7]
    mass: 60
  - id: chair
    name: chair
    aliases: [seat, stool, armchair]
    room: living_room
    centre: [8.1, 9.45]
    size: [0.5, 0.5]
    mass: 20

user:
  id: user
  name: you
  aliases: [me, user, to me, the user, my owner, person, human]
  "on": couch
  pos: [10.75, 9.45]
