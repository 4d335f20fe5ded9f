# A second world: a 16 m x 9 m office floor seen from above (x to the east, y to the north,
# metres), laid out unlike the apartment: a corridor across the middle, three rooms to
# the north (a meeting room, an open-plan office, a tea kitchen), two to the south
# (reception, a copy room). Its dock is the "power station"; its devices are a screen,
# a lamp, a coffee machine and a printer; its containers a fridge and a supply cabinet.
# The format is that of worlds/apartment.yaml (docs/user-guide.md, "Your own world").
#
#   y=9 +------------+-----------------------+------------+
#       |  meeting   |       open plan       )  kitchen   |
#   5   +--door------+------(opening)--------+----door----+
#       |  corridor                                power  |
#   3   +----door--------------+-------------door---------+
#       |   reception          |       copy room          |
#   y=0 +----------------------+--------------------------+
#      x=0                    x=7                        x=16
name: office
size: [16, 9]

robot:                      # starts at the dock (the thing with categories: [dock])
  radius: 0.25
  battery: 100
  speed: 1.0

rooms:
  - id: meeting_room
    name: meeting room
    aliases: [boardroom, conference room, meeting space]
    rect: [0, 5, 5, 9]
    centre: [2.6, 5.8]
  - id: open_plan
    name: open plan office
    aliases: [office, open plan, open office, workspace, desks]
    rect: [5, 5, 12, 9]
    centre: [8.5, 6.4]
  - id: tea_kitchen
    name: kitchen
    aliases: [tea kitchen, kitchenette, break room, pantry]
    rect: [12, 5, 16, 9]
    centre: [14.2, 6.6]
  - id: corridor
    name: corridor
    aliases: [hallway, hall, passage]
    rect: [0, 3, 16, 5]
    centre: [5.0, 4.0]
  - id: reception
    name: reception
    aliases: [lobby, front office, entrance]
    rect: [0, 0, 7, 3]
    centre: [3.6, 2.2]
  - id: copy_room
    name: copy room
    aliases: [print room, printing room, copier room]
    rect: [7, 0, 16, 3]
    centre: [11.5, 1.6]

walls:
  # outer walls
  - [0, 0, 16, 0]
  - [16, 0, 16, 9]
  - [0, 9, 16, 9]
  - [0, 0, 0, 9]
  # the north rooms | the corridor (gaps: meeting_room_door, the open-plan opening,
  # tea_kitchen_door)
  - [0, 5, 2, 5]
  - [3.2, 5, 7, 5]
  - [9, 5, 13.5, 5]
  - [14.7, 5, 16, 5]
  # meeting room | open plan
  - [5, 5, 5, 9]
  # open plan | kitchen (gap: the serving hatch)
  - [12, 5, 12, 6.5]
  - [12, 8, 12, 9]
  # the corridor | the south rooms (gaps: reception_door, copy_room_door)
  - [0, 3, 3, 3]
  - [4.2, 3, 11, 3]
  - [12.2, 3, 16, 3]
  # reception | copy room
  - [7, 0, 7, 3]

doors:
  - id: meeting_room_door
    name: meeting room door
    aliases: [door to the meeting room, boardroom door]
    between: [corridor, meeting_room]
    segment: [2, 5, 3.2, 5]
    open: false
  - id: tea_kitchen_door
    name: kitchen door
    aliases: [door to the kitchen, tea kitchen door]
    between: [corridor, tea_kitchen]
    segment: [13.5, 5, 14.7, 5]
    open: true
  - id: reception_door
    name: reception door
    aliases: [door to reception, lobby door]
    between: [corridor, reception]
    segment: [3, 3, 4.2, 3]
    open: true
  - id: copy_room_door
    name: copy room door
    aliases: [door to the copy room, print room door]
    between: [corridor, copy_room]
    segment: [11, 3, 12.2, 3]
    open: false

openings:
  - id: open_plan_entrance
    between: [corridor, open_plan]
    segment: [7, 5, 9, 5]
  - id: serving_hatch
    between: [open_plan, tea_kitchen]
    segment: [12, 6.5, 12, 8]

furniture:
  # meeting room
  - id: meeting_table
    name: meeting table
    aliases: [table, conference table, boardroom table]
    categories: [surface]
    room: meeting_room
    rect: [1.5, 6.5, 3.5, 7.7]
    front: east
  - id: wall_screen
    name: screen
    aliases: [tv, television, monitor, display, wall screen, projector]
    categories: [device]
    room: meeting_room
    rect: [0.1, 6.4, 0.3, 7.8]
    front: east
    "on": false
  # open plan
  - id: work_desk
    name: desk
    aliases: [my desk, work desk, writing desk]
    categories: [surface]
    room: open_plan
    rect: [6.0, 7.8, 7.6, 8.6]
    front: south
  - id: hot_desk
    name: hot desk
    aliases: [spare desk, other desk, second desk]
    categories: [surface]
    room: open_plan
    rect: [9.0, 7.8, 10.6, 8.6]
    front: south
  - id: desk_lamp
    name: lamp
    aliases: [desk lamp, light, reading lamp, the light]
    categories: [device]
    room: open_plan
    rect: [8.0, 8.5, 8.4, 8.9]
    front: south
    "on": false
  - id: reading_chair
    name: armchair
    aliases: [chair, reading chair, easy chair]
    categories: [seat]
    room: open_plan
    rect: [10.8, 5.2, 11.9, 6.0]
    front: west
  # kitchen
  - id: office_fridge
    name: fridge
    aliases: [refrigerator, office fridge, fridge freezer]
    categories: [container]
    room: tea_kitchen
    rect: [15.2, 7.9, 15.9, 8.9]
    front: west
    open: false
  - id: coffee_machine
    name: coffee machine
    aliases: [coffee maker, espresso machine, coffee]
    categories: [device]
    room: tea_kitchen
    rect: [13.0, 8.4, 14.0, 8.9]
    front: south
    "on": false
  - id: tea_counter
    name: counter
    aliases: [kitchen counter, worktop, countertop]
    categories: [surface]
    room: tea_kitchen
    rect: [12.1, 5.1, 13.0, 6.2]
    front: east
  # corridor
  - id: power_station
    name: power station
    aliases: [dock, charger, charging station, charging dock, base, home, your dock,
              your base, docking station]
    categories: [dock]
    room: corridor
    rect: [15.0, 3.05, 15.9, 3.3]
    front: north
  - id: coat_rack
    name: coat rack
    aliases: [coat stand, coat hooks, hooks]
    room: corridor
    rect: [0.1, 3.6, 0.5, 4.4]
    front: east
  # reception
  - id: reception_desk
    name: reception desk
    aliases: [front desk, welcome desk, counter at reception]
    categories: [surface]
    room: reception
    rect: [2.0, 0.8, 4.5, 1.5]
    front: north
  - id: waiting_sofa
    name: sofa
    aliases: [couch, settee, waiting sofa]
    categories: [seat]
    room: reception
    rect: [5.0, 0.1, 6.9, 0.9]
    front: north
  # copy room
  - id: printer
    name: printer
    aliases: [copier, photocopier, printer copier, copy machine]
    categories: [device]
    room: copy_room
    rect: [8.0, 0.1, 9.2, 0.8]
    front: north
    "on": false
  - id: supply_cabinet
    name: supply cabinet
    aliases: [cabinet, cupboard, stationery cupboard, supplies]
    categories: [container]
    room: copy_room
    rect: [14.5, 0.1, 15.9, 0.7]
    front: north
    open: false
  - id: paper_shelf
    name: shelf
    aliases: [paper shelf, shelves, rack]
    categories: [surface]
    room: copy_room
    rect: [7.1, 2.0, 7.5, 2.9]
    front: east

objects:
  - id: laptop
    name: laptop
    aliases: [notebook computer, computer, my laptop]
    "on": work_desk
  - id: stapler
    name: stapler
    aliases: [staple gun, the stapler]
    "on": hot_desk
  - id: coffee_mug
    name: mug
    aliases: [cup, coffee cup, coffee mug, my mug]
    "on": tea_counter
  - id: office_keys
    name: keys
    aliases: [key, keycard, my keys, office keys, key card]
    "on": reception_desk
  - id: notepad
    name: notepad
    aliases: [notebook, pad, writing pad]
    "on": meeting_table
  - id: water_bottle
    name: bottle
    aliases: [water bottle, bottle of water]
    "on": meeting_table
  - id: milk
    name: milk
    aliases: [milk carton, carton of milk]
    "in": office_fridge
  - id: paper
    name: paper
    aliases: [printer paper, ream, ream of paper, paper pack]
    "in": supply_cabinet
  - id: badge
    name: badge
    aliases: [id badge, visitor badge, lanyard, my badge]
    "on": paper_shelf
    known: false

obstacles:  # dynamic and heavy: the robot cannot push them, only drive around them
  - id: mail_trolley
    name: trolley
    aliases: [mail trolley, cart, mail cart, trolley cart]
    room: reception
    centre: [5.8, 2.1]      # beside the straight way from the reception door to the sofa
    size: [0.8, 0.5]
    mass: 40

user:
  id: user
  name: you
  aliases: [me, user, to me, the user, my owner, person, human]
  "on": reading_chair
  pos: [11.35, 5.6]
