pack:
  name: mdi-bt/logistics
  source: DiaGBT init-memory (MDI-BT, Boost Software License 1.0)
  folder: logistics
  actions:
  - grab_package
  - interrupt_operation
  - moving_package
  - notification_exception
  - place_package
  - route_plan
  conditions:
  - correct_positioning
  - envs_safety
  - package_detection
  - package_type
  rules: 29
