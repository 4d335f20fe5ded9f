<?xml version="1.0"?>
<!-- SubTrees three deep, each remapping its ports from the caller's. -->
<root BTCPP_format="4" main_tree_to_execute="Serve">
  <BehaviorTree ID="Serve">
    <Sequence>
      <SubTree ID="Bring" object="apple" place="fridge"/>
      <SubTree ID="Bring" object="cup" place="kitchen_counter"/>
    </Sequence>
  </BehaviorTree>
  <BehaviorTree ID="Bring">
    <Sequence>
      <SubTree ID="Fetch" what="{object}" where="{place}"/>
      <go_to target="user"/>
      <give object="{object}"/>
    </Sequence>
  </BehaviorTree>
  <BehaviorTree ID="Fetch">
    <Sequence>
      <go_to target="{where}"/>
      <Timeout msec="30000"><pick object="{what}"/></Timeout>
    </Sequence>
  </BehaviorTree>
  <TreeNodesModel>
    <SubTree ID="Bring">
      <input_port name="object" type="object"/>
      <input_port name="place" type="place"/>
    </SubTree>
    <SubTree ID="Fetch">
      <input_port name="what" type="object"/>
      <input_port name="where" type="place"/>
    </SubTree>
    <Action ID="go_to"><input_port name="target"/></Action>
    <Action ID="pick"><input_port name="object"/></Action>
    <Action ID="give"><input_port name="object"/></Action>
  </TreeNodesModel>
</root>
