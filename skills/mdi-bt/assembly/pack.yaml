pack:
  name: mdi-bt/assembly
  source: DiaGBT init-memory (MDI-BT, Boost Software License 1.0)
  folder: assembly
  actions:
  - assembly
  - check_assembly
  - grab_parts
  - interrupt_assembly
  - positioning_parts
  - request_help
  conditions:
  - correct_positioning
  - envs_safety
  - part_status
  - parts_detection
  rules: 30
