<?xml version="1.0"?>
<!-- A Groot2-style file: a main tree calling a subtree whose ports the model declares. -->
<root BTCPP_format="4" main_tree_to_execute="Fetch">
  <BehaviorTree ID="Fetch">
    <Sequence name="fetch the cup">
      <SubTree ID="GoAndPick" place="kitchen_counter" object="cup"/>
      <go_to target="user"/>
      <give object="cup"/>
    </Sequence>
  </BehaviorTree>
  <BehaviorTree ID="GoAndPick">
    <Sequence>
      <go_to target="{place}"/>
      <Fallback>
        <is_holding object="{object}"/>
        <RetryUntilSuccessful num_attempts="2">
          <pick object="{object}"/>
        </RetryUntilSuccessful>
      </Fallback>
    </Sequence>
  </BehaviorTree>
  <TreeNodesModel>
    <SubTree ID="GoAndPick">
      <input_port name="place" type="place"/>
      <input_port name="object" type="object"/>
    </SubTree>
    <Action ID="go_to"><input_port name="target"/></Action>
    <Action ID="pick"><input_port name="object"/></Action>
    <Action ID="give"><input_port name="object"/></Action>
    <Condition ID="is_holding"><input_port name="object"/></Condition>
  </TreeNodesModel>
</root>
