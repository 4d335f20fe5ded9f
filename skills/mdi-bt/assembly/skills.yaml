skills:
- name: assembly
  kind: action
  description: assembling specific parts into predetermined positions
  synonyms:
  - integration
  - assembling
  - construction
  - fabrication
  - building
  - composition
  - joining
  - fitting
  - mounting
  - part integration
  - component assembly
  - piece joining
  - unit construction
  - element integration
  - module assembly
  - item joining
  - segment assembly
  - section integration
  - assemble the parts
  - assemble it
  - element assembly
  patterns:
  - ^(part|component|piece|unit|element).*(integration|assembly|joining|construction)$
  - ^(assembl|join|integrat|construct|integrat).*(part|component|piece|unit|element|section|item|segment|it|module)
  provenance:
    source: imported
    file: actions/assembly.xml
  version: 1
- name: check_assembly
  kind: action
  description: check if a specific assembly task has been completed
  synonyms:
  - inspect assembly
  - verify integration
  - examine assembly
  - review construction
  - validate joining
  - assess assembly
  - audit integration
  - confirm piece joining
  - scrutinize component assembly
  - check unit construction
  patterns:
  - ^(inspect|verif|examin|review|scrutiniz).*(assembly|integration|construction|joining)$
  - ^(validat|assess|audit|confirm|check).*(assembly|integration|construction|joining)$
  provenance:
    source: imported
    file: actions/check_assembly.xml
  version: 1
- name: grab_parts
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
    file: actions/grab_parts.xml
  version: 1
- name: interrupt_assembly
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
  patterns:
  - ^(halt|disrupt|break.*off|suspend|terminat).*(integration|assembly|construction|joining|operation)$
  - ^(interrupt|abort|ceas|paus|hold.*up).*(integration|assembly|construction|joining|operation)$
  provenance:
    source: imported
    file: actions/interrupt_assembly.xml
  version: 1
- name: positioning_parts
  kind: action
  description: accurately determine the position of components by means of perception and calculation
  synonyms:
  - placing elements
  - arranging components
  - setting up parts
  - aligning elements
  - positioning components
  - adjusting pieces
  - placing objects
  - organizing elements
  - installing components
  - configuring parts
  - position them correctly
  - position the parts
  patterns:
  - ^(plac|set|alig|position|adjust).*(element|component|part|piece|object|correctly)
  - ^(organiz|install|configur).*(element|component|part|piece|object|correctly)
  provenance:
    source: imported
    file: actions/positioning_parts.xml
  version: 1
- name: request_help
  kind: action
  description: ask for human help
  synonyms:
  - seek assistance
  - ask for help
  - request aid
  - call for support
  - seek support
  - ask for assistance
  - request for help
  - solicit help
  patterns:
  - ^(seek|ask|request|call|solicit).*(assist|help|aid|support)
  provenance:
    source: imported
    file: actions/request_help.xml
  version: 1
- name: correct_positioning
  kind: condition
  description: through sensor data or visual feedback, check whether the predetermined correct position
    has been reached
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
  patterns:
  - ^(adjust|rectif|fix|align|rectif|proper|rectif|correct|revis).*(align|placement|position|configuration|arrangement)
  - ^(align|placement|position|configuration|arrangement).*(adjust|rectif|fix|align|rectif|proper|rectif|correct|revis)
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
- name: part_status
  kind: condition
  description: each component is inspected to determine its working condition, integrity and usability
  synonyms:
  - component condition
  - part state
  - element status
  - piece condition
  - part health
  - check the quality
  - component health
  - element well-being
  - status of components
  - state of elements
  - piece well-being
  patterns:
  - ^(component|part|element|piec).*(condition|state|health|quality|well-being)$
  - ^(condition|state|health|quality|well-being).*(component|part|element|piec)
  provenance:
    source: imported
    file: conditions/part_status.xml
  version: 1
- name: parts_detection
  kind: condition
  description: scan and probe the environment for the location and presence of specific components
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
  - ^(element|component|part|piec).*(sensing|detection|identification|inspection|recognition)$
  - ^(sens|detect|identificat|inspect|recogni).*(element|component|part|piece)
  provenance:
    source: imported
    file: conditions/parts_detection.xml
  version: 1
