<?xml version="1.0"?>
<!-- The battery is re-checked on every tick while the robot drives; a fallback charges. -->
<root BTCPP_format="4" main_tree_to_execute="Drive">
  <BehaviorTree ID="Drive">
    <ReactiveFallback>
      <ReactiveSequence>
        <battery_ok/>
        <path_clear target="bedroom"/>
        <go_to target="bedroom"/>
      </ReactiveSequence>
      <Sequence>
        <go_to target="dock"/>
        <charge/>
      </Sequence>
    </ReactiveFallback>
  </BehaviorTree>
  <TreeNodesModel>
    <Condition ID="battery_ok"/>
    <Condition ID="path_clear"><input_port name="target"/></Condition>
    <Action ID="go_to"><input_port name="target"/></Action>
    <Action ID="charge"/>
  </TreeNodesModel>
</root>
