<?xml version="1.0"?>
<!-- Look in each room until one search succeeds: Inverter(LoopString(Inverter(...))). -->
<root BTCPP_format="4" main_tree_to_execute="Find">
  <BehaviorTree ID="Find">
    <Sequence>
      <Inverter>
        <LoopString queue="kitchen;living_room;bedroom" value="{item}">
          <Inverter>
            <SubTree ID="LookIn" room="{item}" object="phone"/>
          </Inverter>
        </LoopString>
      </Inverter>
      <say text="found it"/>
    </Sequence>
  </BehaviorTree>
  <BehaviorTree ID="LookIn">
    <Sequence>
      <go_to target="{room}"/>
      <look_for object="{object}"/>
    </Sequence>
  </BehaviorTree>
  <TreeNodesModel>
    <SubTree ID="LookIn">
      <input_port name="room" type="room"/>
      <input_port name="object" type="object"/>
    </SubTree>
    <Action ID="go_to"><input_port name="target"/></Action>
    <Action ID="look_for"><input_port name="object"/></Action>
    <Action ID="say"><input_port name="text"/></Action>
  </TreeNodesModel>
</root>
