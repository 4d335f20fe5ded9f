controllers:
- name: parallel
  explanation: allows multiple sub tasks to execute simultaneously without affecting each other to improve
    efficiency and flexibility
  synonyms:
  - parallel execution
  - multitasking
  - synchronized execution
  - concurrent execution
  - synchronized operation
  - parallel operation
  - simultaneous operation
  - oncurrent operation
  - at the same time if necessary
  - at the same time
  patterns:
  - ^(parallel|concurrent|synchronized|simultaneous|oncurrent).*(execution|operation)$
  - ^(do.*?|work.*?|carry.*?|juggl.*?|handl.*?|taackl.*?|run.*?).*(together|simultaneously|at the same
    time|parallel)$
- name: selector
  explanation: a suitable task is selected from multiple candidate sub tasks for execution according to
    condition evaluation
  synonyms:
  - fallback
  - choose one to execute
  - pick one to perform
  - select one and proceed
  - opt for one to handle
  - make a choice and operate
  - decide on one to execute
  - pick one to carry out
  - choose one to implement
  patterns:
  - ^(choos.*?one|pick.*?one|select.*?|opt.*?one|mak.*?|decid.*?one).*(execute|perform|proceed|handle|operate|implement)^
- name: sequence
  explanation: execute sub tasks sequentially in a predetermined order to achieve step-by-step completion
    of complex tasks
  synonyms:
  - sequentially execute
  - order
  - perform step by step
  - operate in order
  - execute in sequence
  - perform consecutively
  - progressively carry out
  - implement gradually
  - check that all parts needed for assembly are available
  - execute one by one
  patterns:
  - ^(sequen.*?|progressively).*(execute|step by step|in order|in sequence|carry out|gradually|one by
    one)$
  - ^(execut.*?|perform.*?|order|operat.*?|implement.*?).*(step by step|in order|in sequence|gradually|one
    by one)$
