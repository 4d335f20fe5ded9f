skills:
- name: check_cleanliness
  kind: action
  description: inspect the cleanliness of cleaned areas or objects to verify that predetermined standards
    of cleanliness are met
  synonyms:
  - inspect tidiness
  - verify cleanliness
  - examine hygiene
  - assess neatness
  - evaluate cleanliness
  - review sanitation
  - scrutinize cleanness
  - gauge tidiness
  - check hygiene
  patterns:
  - ^(inspect|verify|examin|assess|check).*(tidiness|cleanliness|hygiene|neatness|sanitation)
  - ^(evaluat|review|scrutiniz|gaug).*(tidiness|cleanliness|hygiene|neatness|sanitation)
  provenance:
    source: imported
    file: actions/check_cleanliness.xml
  version: 1
- name: clean_area
  kind: action
  description: clean up in accordance with the specified requirements to remove debris, dirt, etc. in
    the specified area
  synonyms:
  - tidying space
  - sanitizing zone
  - scrubbing region
  - cleansing spot
  - purifying vicinity
  - washing territory
  - maintaining area
  - tidying up space
  - disinfecting locale
  patterns:
  - ^(tidy|sanitiz|scrubb|cleans).*(space|zone|region|vicinity|territory|area|locale)
  - ^(disinfect|tidy|maintain|wash).*(space|zone|region|vicinity|territory|area|locale)
  provenance:
    source: imported
    file: actions/clean_area.xml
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
- name: navigate_to_area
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
    file: actions/navigate_to_area.xml
  version: 1
- name: request_help
  kind: action
  description: make a request to a human for help or support
  synonyms:
  - seek assistance
  - ask for help
  - request aid
  - call for support
  - seek support
  - ask for assistance
  - request for help
  - if both conditions are met
  - execute the action of request help
  - solicit help
  patterns:
  - ^(seek|ask|request|call|solicit).*(assist|help|aid|support)
  provenance:
    source: imported
    file: actions/request_help.xml
  version: 1
- name: use_cleaning_tools
  kind: action
  description: select the appropriate cleaning tools during the cleaning process and use them correctly
    to complete the cleaning task
  synonyms:
  - utilizing cleaning implement
  - employing cleaning utensil
  - using sanitation tool
  - applying cleaning equipment
  - making use of cleaning instrument
  - leveraging cleaning device
  - using cleanliness tool
  - employing hygiene utensil
  - utilizing cleansing appliance
  patterns:
  - ^(utiliz|employ|using?|apply|mak|leverag).*(implement|utensil|tool|equipment|instrument|device|appliance)
  provenance:
    source: imported
    file: actions/use_cleaning_tools.xml
  version: 1
- name: clean_area_detection
  kind: condition
  description: use scanning or detection technology to identify and determine areas or locations that
    require cleanup
  synonyms:
  - detect areas needing cleaning
  - inspect places requiring cleanup
  - identify regions in need of cleaning
  - recognize zones that need to be cleaned
  - examine areas needing cleaning
  - ascertain areas requiring sweeping
  - check for areas with cleaning needs
  - survey locations needing cleaning
  - discover spots that require tidying
  patterns:
  - ^(detect|inspect|identif|recogniz).*(need|requir).*(clean|sweep|tidy)
  - ^(examin|ascert|check|survey|discover).*(need|requir).*(clean|sweep|tidy)
  provenance:
    source: imported
    file: conditions/clean_area_detection.xml
  version: 1
- name: cleaning_tool_detection
  kind: condition
  description: use scanning or inspection techniques to discover and identify available cleaning tools
    so that the proper tool can be selected for the cleaning task
  synonyms:
  - verify readiness of cleaning tools
  - confirm preparedness of cleaning implements
  - check if cleaning tools are ready
  - validate availability of prepared cleaning equipment
  - ensure cleaning tools are prepared
  - examine if cleaning instruments are set
  - ascertain if cleaning tools are ready
  - inspect if cleaning supplies are ready
  - cross-check if cleaning tools are prepared
  patterns:
  - ^(verify|confirm|check).*(readiness|ready|preparedness|avail|prepared|).*(tool|implement|equipment|instrument|suppl)
  - ^(validat|ensur|examin|ascertain|inspect|cross-check).*(readiness|ready|preparedness|avail|prepared|).*(tool|implement|equipment|instrument|suppl)
  provenance:
    source: imported
    file: conditions/cleaning_tool_detection.xml
  version: 1
- name: cleanliness
  kind: condition
  description: check the cleanliness of an area or object after completing a cleaning task to verify that
    it was cleaned as expected
  synonyms:
  - check cleanliness of the area
  - verify tidiness of the region
  - confirm cleanliness of the zone
  - inspect cleanliness level of the place
  - ensure cleanliness of the area
  - examine hygiene of the location
  - ascertain cleanliness level of the premises
  - cross-check tidiness of the vicinity
  - review cleanliness of the environment
  patterns:
  - ^(check|verify|confirm.|inspect.).*(cleanliness|tidiness|hygiene).*(area|region|zone|place|location|env)
  - ^(ensur|examin|ascertain|review).*(cleanliness|tidiness|hygiene).*(area|region|zone|place|location|env)
  provenance:
    source: imported
    file: conditions/cleanliness.xml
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
