pack:
  name: mdi-bt/cooking
  source: DiaGBT init-memory (MDI-BT, Boost Software License 1.0)
  folder: cooking
  actions:
  - execution_steps
  - finish_cooking
  - interrupt_operation
  - prepare_food
  - request_intervention
  - use_cooking_tools
  conditions:
  - cooking_utensils
  - envs_safety
  - food_preparation
  - step_complete_detection
  rules: 29
