<?xml version="1.0"?>
<!-- A memory sequence and fallback mix, a ForceFailure, and a door opened on the way. -->
<root BTCPP_format="4" main_tree_to_execute="ToBedroom">
  <BehaviorTree ID="ToBedroom">
    <SequenceWithMemory>
      <Fallback>
        <is_open target="bedroom_door"/>
        <Sequence _description="repair: the bedroom door is closed on the way">
          <go_to target="bedroom_door"/>
          <open target="bedroom_door"/>
        </Sequence>
      </Fallback>
      <go_to target="bedroom"/>
      <Fallback>
        <ForceFailure><look_for object="keys"/></ForceFailure>
        <look_for object="phone"/>
      </Fallback>
    </SequenceWithMemory>
  </BehaviorTree>
  <TreeNodesModel>
    <Condition ID="is_open"><input_port name="target"/></Condition>
    <Action ID="go_to"><input_port name="target"/></Action>
    <Action ID="open"><input_port name="target"/></Action>
    <Action ID="look_for"><input_port name="object"/></Action>
  </TreeNodesModel>
</root>
