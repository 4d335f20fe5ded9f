<?xml version="1.0"?>
<!-- Per room a different job: Switch3 on the loop's {room}, the last child the default. -->
<root BTCPP_format="4" main_tree_to_execute="Chores">
  <BehaviorTree ID="Chores">
    <LoopString queue="kitchen;bedroom;hall;bathroom" value="{room}">
      <Sequence>
        <go_to target="{room}"/>
        <Switch3 variable="{room}" case_1="kitchen" case_2="bedroom" case_3="bathroom">
          <close target="fridge"/>
          <switch_off target="lamp"/>
          <open target="bathroom_door"/>
          <say text="nothing to do in {room}"/>
        </Switch3>
      </Sequence>
    </LoopString>
  </BehaviorTree>
  <TreeNodesModel>
    <Action ID="go_to"><input_port name="target"/></Action>
    <Action ID="close"><input_port name="target"/></Action>
    <Action ID="open"><input_port name="target"/></Action>
    <Action ID="switch_off"><input_port name="target"/></Action>
    <Action ID="say"><input_port name="text"/></Action>
  </TreeNodesModel>
</root>
