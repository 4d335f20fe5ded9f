pack:
  name: mdi-bt/cleaning
  source: DiaGBT init-memory (MDI-BT, Boost Software License 1.0)
  folder: cleaning
  actions:
  - check_cleanliness
  - clean_area
  - interrupt_operation
  - navigate_to_area
  - request_help
  - use_cleaning_tools
  conditions:
  - clean_area_detection
  - cleaning_tool_detection
  - cleanliness
  - envs_safety
  rules: 29
