skills:
- name: execution_steps
  kind: action
  description: the ability to plan and actually execute overall tasks based on predetermined steps, ensuring
    that tasks are completed in sequence and as planned
  synonyms:
  - follow cooking steps for actions
  - operate according to cooking sequence
  - perform actions based on culinary process
  - proceed with actions as per kitchen steps
  - execute actions following cooking procedure
  - adhere to cooking guide for actions
  - carry out actions according to culinary steps
  - operate in recipe order
  - follow culinary steps for actions
  patterns:
  - ^(follow|accord|base|proce|execut|adhere|order).*(step|sequence|culinary|procedure|action|guide)
  - ^(step|sequence|culinary|procedure|action|guide).*(follow|accord|base|proce|execut|adhere|order)
  provenance:
    source: imported
    file: actions/execution_steps.xml
  version: 1
- name: finish_cooking
  kind: action
  description: after the cooking process is complete, the ability to perform finishing tasks such as cleanup
    and tidying ensures that the kitchen or work area is restored to a tidy state
  synonyms:
  - complete the entire cooking process
  - finish the entire culinary procedure
  - conclude the entire cooking sequence
  - accomplish the whole cooking procedure
  - wrap up the complete cooking process
  - finalize the entire culinary process
  - successfully complete the entire cooking operation
  - complete the full ingredient preparation
  - fulfill the entire cooking journey
  - when the cooking is complete
  - stop cooking
  - complete cooking process
  - complete the cooking process
  patterns:
  - ^(complet|finish|conclud|accomplish|wrap up|finaliz|fulfill).*(process|procedure|sequence|operat|preparation|journey)
  - ^(process|procedure|sequence|operat|preparation|journey).*(complet|finish|conclud|accomplish|wrap
    up|finaliz|fulfill)
  provenance:
    source: imported
    file: actions/finish_cooking.xml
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
- name: prepare_food
  kind: action
  description: the ability to prepare food following specific steps and recipes, including handling, cooking
    and presentation
  synonyms:
  - prepare ingredients
  - handle raw materials
  - prepping food
  - process ingredients
  - organize ingredients
  - arrange foodstuffs
  - ready food materials
  - pre-process food items
  - culinary preparation
  - food preparation
  - add ingredients
  patterns:
  - ^(prepar|handl|process|organiz).*(ingredient|material|food|preparation)
  - ^(ingredient|material|food|preparation).*(prepar|handl|process|organiz)
  provenance:
    source: imported
    file: actions/prepare_food.xml
  version: 1
- name: request_intervention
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
    file: actions/request_intervention.xml
  version: 1
- name: use_cooking_tools
  kind: action
  description: use kitchen utensils (such as pots, knives, stoves, etc.) for cooking
  synonyms:
  - use cooking utensils for cooking operation
  - employ kitchen tools for cooking
  - utilize culinary equipment for cooking action
  - cook with cooking implements
  - utilize kitchen devices for cooking task
  - use cooking tools for culinary preparation
  - employ cooking instruments for cooking activity
  - use cookware for cooking
  - utilize culinary gear for cooking process
  - prepare the required cooking utensils and check the environment safety
  patterns:
  - ^(use|employ|utiliz|cook|prepar).*(cook|kitchen|).*(utensils|tools|equipment|devices|cookware|gear)
  provenance:
    source: imported
    file: actions/use_cooking_tools.xml
  version: 1
- name: cooking_utensils
  kind: condition
  description: check that the required cooking tools meet specific cooking needs and requirements
  synonyms:
  - verify presence of necessary tools
  - confirm possession of required tools
  - check for essential equipment
  - validate availability of needed tools
  - ensure possession of required tools
  - examine presence of necessary tools
  - ascertain presence of essential tools
  - inspect preparedness with needed tools
  - verify existence of necessary implements
  patterns:
  - ^(verify|confirm|check|validat).*(tools|equipment|cookware|kitchenware)
  - ^(ensur|examin|ascert|inspect).*(tools|equipment|cookware|kitchenware)
  provenance:
    source: imported
    file: conditions/cooking_utensils.xml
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
- name: food_preparation
  kind: condition
  description: check that required ingredients meet specific culinary needs and requirements
  synonyms:
  - verify ingredient readiness
  - confirm ingredient preparation
  - check for ingredient readiness
  - validate ingredient preparedness
  - ensure ingredient is ready
  - examine ingredient preparation
  - ascertain ingredient readiness
  - inspect ingredient preparedness
  - verify ingredient is prepared
  patterns:
  - ^(verif|confirm|check).*(food|ingredient|material|component).*(ready|readiness|prepare|ready|prepare)
  provenance:
    source: imported
    file: conditions/food_preparation.xml
  version: 1
- name: step_complete_detection
  kind: condition
  description: step-by-step checks that each task step has been completed to ensure that the task is running
    smoothly as planned
  synonyms:
  - confirm previous action is done
  - check if previous phase is finished
  - validate completion of preceding task
  - ensure completion of previous stage
  - examine status of prior step
  - ascertain completion of earlier phase
  - inspect readiness of prior step
  - verify accomplishment of previous action
  patterns:
  - ^(verify|confirm|check|ascert).*(previous|preced|earlier|prior).*(action|task|phase|step)
  - ^(validat|ensur|examin|inspect).*(previous|preced|earlier|prior).*(action|task|phase|step)
  provenance:
    source: imported
    file: conditions/step_complete_detection.xml
  version: 1
