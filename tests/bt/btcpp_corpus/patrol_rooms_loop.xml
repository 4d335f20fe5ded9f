<?xml version="1.0"?>
<!-- A loop over a written-out queue, the current room on the blackboard as {room}. -->
<root BTCPP_format="4" main_tree_to_execute="Patrol">
  <BehaviorTree ID="Patrol">
    <Sequence>
      <LoopString queue="kitchen;living_room;bedroom;bathroom" value="{room}">
        <Sequence>
          <go_to target="{room}"/>
          <say text="{room}"/>
        </Sequence>
      </LoopString>
      <go_to target="user"/>
    </Sequence>
  </BehaviorTree>
  <TreeNodesModel>
    <Action ID="go_to"><input_port name="target"/></Action>
    <Action ID="say"><input_port name="text"/></Action>
  </TreeNodesModel>
</root>
