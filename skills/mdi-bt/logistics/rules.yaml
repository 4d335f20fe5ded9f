unambiguous:
- demo: detect the package type and grab it, then place it at the target location
  intent: (detect the package type) and (grab it), then (place it at the target location)
  pattern: ^(detect.*) and (grab.*), then (place.*at.*)$
- demo: grab the package and mail it to the target location at the same time.
  intent: (grab the package) and (mail it to the target location) (at the same time)
  pattern: ^(grab.*) and (mail.*)(at the same time)$
- demo: complete the whole cooking process
  intent: (complete the whole cooking process)
  pattern: ^(complete.*process)$
- demo: check the safety of the environment, grab the package, and then move it to the target location.
  intent: (check the safety of the environment), (grab the package), and then (move it to the target location)
  pattern: ^(check.*), (grab.*), and then (move.*location)$
- demo: interrupt the assembly if the environment is unsafe, otherwise assemble the parts and check the
    quality.
  intent: (interrupt the assembly) (if the environment is unsafe), otherwise (assemble the parts) and
    (check the quality)
  pattern: ^(interrupt.*) (if.*), otherwise (assemble.*) and (check.*)$
- demo: retrieve the parts that meet the positioning requirements and check the quality after assembly
  intent: (retrieve the parts) that (meet the positioning requirements) and (check the quality) after
    (assembly)
  pattern: ^(retrieve.*) that (meet.*) and (check.*) after (assembly)$
- demo: retrieve the necessary parts and position them correctly before assembly
  intent: (retrieve the necessary parts) and (position them correctly) before (assembly)
  pattern: ^(retrieve.*) and (position.*) before (assembly.*)$
- demo: assemble the parts securely
  intent: (assemble the parts securely)
  pattern: ^(assemble.*parts.*securely)$
- demo: grab the necessary parts, position them correctly, and then assemble the parts
  intent: (grab the necessary parts), (position them correctly), and then (assemble the parts)
  pattern: ^(grab.*), (position.*), and then (assemble.*)$
- demo: request human assistance if necessary
  intent: (request human assistance) if necessary
  pattern: ^(request.*) if necessary$
- demo: check the component status, and then assemble the parts
  intent: (check the component status), and then (assemble the parts)
  pattern: ^(check.*), and then (assemble.*)$
- demo: check the component status, and then check the assembly quality
  intent: (check the component status), and then (check the assembly quality)
  pattern: ^(check.*), and then (check.*)$
- demo: request human assistance and grab the parts at the same time if necessary
  intent: (request human assistance) and (grab the parts) (at the same time if necessary)
  pattern: ^(request.*) and (grab.*) (at the same.*?)$
- demo: check that all parts needed for assembly are available, then start the assembly process
  intent: (check that all parts needed for assembly are available), then (start the assembly process)
  pattern: ^(check.*), then (start.*assembly.*)$
- demo: check the component status, and then grab the necessary parts
  intent: (check the component status), and then (grab the necessary parts)
  pattern: ^(check.*), and then (grab.*)$
- demo: grab parts and perform assembly step by step
  intent: (grab parts) and (perform assembly) (step by step)
  pattern: ^(grab.*) and (perform.*) (step by step.*?)$
- demo: request assistance and grab the necessary parts at the same time
  intent: (request assistance) and (grab the necessary parts) (at the same time)
  pattern: ^(request.*) and (grab.*) (at the same time.*?)$
- demo: position the parts correctly for assembly
  intent: (position the parts correctly) for assembly
  pattern: ^(position.*) for assembly$
- demo: package the assembled parts securely for shipping
  intent: (package the assembled parts securely) for shipping
  pattern: ^(package.*) for shipping$
- demo: interrupt operation when encountering obstacles or dangerous situations
  intent: (interrupt operation) when (encountering obstacles or dangerous situations)
  pattern: ^(interrupt.*) when (encountering.*)$
- demo: grab and position the parts, then start the assembly process
  intent: (grab) and (position the parts), then (start the assembly process)
  pattern: ^(grab.*) and (position.*), then (start.*)$
- demo: retrieve the parts that meet the positioning requirements and check the quality after assembly
  intent: (retrieve the parts) that (meet the positioning requirements) and (check the quality) after
    (assembly)
  pattern: ^(retrieve.*) that (meet.*) and (check.*) after (assembly)$
- demo: retrieve the necessary parts and position them correctly before assembly
  intent: (retrieve the necessary parts) and (position them correctly) before (assembly)
  pattern: ^(retrieve.*) and (position.*) before (assembly.*)$
- demo: complete the whole cooking process
  intent: (complete the whole cooking process)
  pattern: ^(complete.*process)$
- demo: please go around this obstacle and get me your phone on the table
  intent: (go around this obstacle) and (get me your phone on the table)
  pattern: ^(go.*) and (get.*phone.*table)$
- demo: get the necessary workpiece, position it correctly, and then assemble it
  intent: (get the necessary workpiece), (position it correctly), and then (assemble it)
  pattern: ^(get.*), (position.*), and then (assemble.*)$
ambiguous:
- instruction: 'execute task: cleaning the kitchen'
  steps:
  - Move to the Kitchen
  - Avoid Obstacles
  - Face the Cleaning Area
  - Scan the Environment
  - Pick Up Cleaning Tools
  - Move to Cleaning Area
  - Clean the Area
  - Put Down Cleaning Tools
  - Request Help
  - Move to the Next Cleaning Area
  - Check Battery Status
- instruction: 'task execution: help me wash the fruits and bring them over'
  steps:
  - grab fruits
  - move to sink
  - wash fruits
  - move to the fruit bowl
  - deliver to the user
  - check battery status
- instruction: 'execution task: help me turn off the TV in the living room and bring me the phone from
    the table'
  steps:
  - move to the living room
  - turn off the TV
  - move to the table
  - pick up the phone
  - deliver the phone to the user
  - check battery status
