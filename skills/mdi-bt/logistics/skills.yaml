skills:
- name: grab_package
  kind: action
  description: through positioning, grasping and gripping, the operation of accurately grasping the specified
    parts is realized
  synonyms:
  - seize components
  - pick up parts
  - grabbing parts
  - grasp elements
  - collect components
  - retrieve pieces
  - acquire elements
  - gather components
  - obtain elements
  - snatch pieces
  - get the necessary workpiece
  patterns:
  - ^(seiz|pick.*up|grab|grasp|obtain|get).*(component|part|element|piece)
  - ^(collect|retriev|acquir|gather|snatch).*(component|part|element|piece)
  provenance:
    source: imported
    file: actions/grab_package.xml
  version: 1
- name: interrupt_operation
  kind: action
  description: to interrupt and stop during the assembly process for unexpected situations or situations
    that require manual intervention
  synonyms:
  - halt integration
  - disrupt assembly
  - break off construction
  - suspend joining
  - interrupt the assembly
  - abort integration
  - cease assembly
  - pause construction
  - interrupt operation
  - interrupted assembly
  - hold up integration
  - terminate joining
  - restart the assembly
  - interrupt
  - assembled and then pause the assembly when an unsafe situation occurs
  patterns:
  - ^(halt|disrupt|break.*off|suspend|interrupt).*(integration|assembly|construction|joining|operation)$
  - ^(abort|ceas|paus|hold.*up|terminat|restart).*(integration|assembly|construction|joining|operation)$
  provenance:
    source: imported
    file: actions/interrupt_operation.xml
  version: 1
- name: moving_package
  kind: action
  description: performs a move operation to reach the package location associated with it
  synonyms:
  - move package to specified location
  - transport package to designated spot
  - place package at designated position
  - transfer package to specified place
  - convey package to designated location
  - carry package to specified spot
  - relocate package to predetermined position
  - shift package to target location
  - move package at specific position
  - migrate package to designated spot
  patterns:
  - ^(move|transport|place|transfer|convey).*(package|workspace|piece|object|it|parcel|deliver|mail).*(location|spot|position|warehouse|pallet|box|area|target|place)
  - ^(carry|relocat|shift|mov|migrat).*(package|workspace|piece|object|it|parcel|deliver|mail).*(location|spot|position|warehouse|pallet|box|area|target|place)
  provenance:
    source: imported
    file: actions/moving_package.xml
  version: 1
- name: notification_exception
  kind: action
  description: send notifications or alerts when anomalies or specific conditions occur
  synonyms:
  - notification exception
  - alert anomaly
  - irregular notification
  - exceptional alert
  - abnormal notice
  - notification irregularity
  - out-of-the-ordinary notification
  - unusual alert
  patterns:
  - ^(alert|notif|send|notic).*(notification|exception|alert|completion|hazard)
  provenance:
    source: imported
    file: actions/notification_exception.xml
  version: 1
- name: place_package
  kind: action
  description: place a package at the current specified location
  synonyms:
  - place package
  - set down parcel
  - position package
  - place parcel
  - lay down package
  - put down delivery
  - arrange package
  - place mail
  - arrange parcel
  - lay down mail
  - place it in the target
  - mail it to the target location
  patterns:
  - ^(plac|set down|position|lay|put).*(package|workspace|piece|object|it|parcel|deliver|mail).*(location|spot|position|warehouse|pallet|box|area|target|place)
  - ^(arrang|mail|unload|stack|pack).*(package|workspace|piece|object|it|parcel|deliver|mail).*(location|spot|position|warehouse|pallet|box|area|target|place)
  - ^(seal|assemble|put down|mov).*(package|workspace|piece|object|it|parcel|deliver|mail).*(location|spot|position|warehouse|pallet|box|area|target|place)
  provenance:
    source: imported
    file: actions/place_package.xml
  version: 1
- name: route_plan
  kind: action
  description: calculate and determine the best route from one location to another
  synonyms:
  - path planning
  - navigation planning
  - route scheduling
  - route design
  - navigation path planning
  - route selection
  - journey planning
  - guided route planning
  - navigation path calculation
  - navigation strategy development
  - choose the correct route
  - complete the target location
  - to the target location
  - choose a route
  - route to the correct destination
  patterns:
  - ^(plan|choos|complete|navigat|guid|calculat|select|design|schedul).*(journey|route|path|location|spot|position|warehouse|pallet|box|area|target|place)
  - ^(journey|route|path|location|spot|position|warehouse|pallet|box|area|target|place).*(plan|choos|complete|navigat|guid|calculat|select|design|schedul)
  provenance:
    source: imported
    file: actions/route_plan.xml
  version: 1
- name: correct_positioning
  kind: condition
  description: check that the object has been placed correctly in the target position
  synonyms:
  - adjust alignment
  - rectify placement
  - fix positioning
  - align properly
  - rectify configuration
  - properly position
  - rectify arrangement
  - correctly align
  - revise position
  - adjust the position
  patterns:
  - ^(adjust|rectify|fix|align|rectify|proper|rectif|correct|revis).*(align|place|position|configurat|arrang|position)
  - ^(align|place|position|configurat|arrang|position).*(adjust|rectify|fix|align|rectify|proper|rectif|correct|revis)
  provenance:
    source: imported
    file: conditions/correct_positioning.xml
  version: 1
- name: envs_safety
  kind: condition
  description: assess your surroundings for potential hazards or obstacles
  synonyms:
  - environmental security check
  - safety assessment of surroundings
  - security verification in environment
  - safety detection of environment
  - surroundings safety evaluation
  - security inspection of environment
  - environmental hazard assessment
  - safety analysis of surroundings
  - environment security scrutiny
  - if the environment is unsafe
  - assessment of environmental well-being
  patterns:
  - ^(check|assess|detect|evaluat).*(environment|surrounding)$
  - ^(inspect|safe.*analysis).*(environment|surrounding)$
  provenance:
    source: imported
    file: conditions/envs_safety.xml
  version: 1
- name: package_detection
  kind: condition
  description: scan and inspect packages around them for information or to confirm status
  synonyms:
  - element sensing
  - component detection
  - element identification
  - part inspection
  - component sensing
  - part recognition
  - part sensing
  - element detection
  - piece identification
  - component identification
  patterns:
  - ^(sens|detect|identif|inspect|recogni|check|scan).*(element|component|part|package|workspace|piece|object|it|parcel|deliver|mail)
  - ^(element|component|part|package|workspace|piece|object|it|parcel|deliver|mail).*(sens|detect|identif|inspect|recogni|check|scan)
  provenance:
    source: imported
    file: conditions/package_detection.xml
  version: 1
- name: package_type
  kind: condition
  description: determining the class or type the package belongs to, e.g. identifying fragile items, documents,
    etc
  synonyms:
  - view package type
  - examine package category
  - inspect parcel classification
  - check package class
  - observe parcel variety
  - browse package kind
  - visit package genre
  - review package grouping
  - package type
  - recognize the type of package
  - detect the package type
  - if the package type is correct
  - select the correct package type
  - identify the package type
  - sort different types of packages
  - choose the correct package type
  - confirm the package type
  patterns:
  - ^(view|examin|inspect|check|observ|brows|choos).*(type|catefory|classification|class|variety|kind|genre|group)
  - ^(visit|review|recogniz|detect|identify|sort|confirm).*(type|catefory|classification|class|variety|kind|genre|group)
  provenance:
    source: imported
    file: conditions/package_type.xml
  version: 1
