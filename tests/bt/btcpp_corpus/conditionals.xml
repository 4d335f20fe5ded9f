<?xml version="1.0"?>
<!-- "close the fridge if it is open", "if the tv is off switch it on, otherwise say so". -->
<root BTCPP_format="4" main_tree_to_execute="Evening">
  <BehaviorTree ID="Evening">
    <Sequence>
      <IfThenElse>
        <is_open target="fridge"/>
        <close target="fridge"/>
        <AlwaysSuccess/>
      </IfThenElse>
      <IfThenElse>
        <is_on target="tv"/>
        <say text="the tv is on already"/>
        <switch_on target="tv"/>
      </IfThenElse>
      <IfThenElse>
        <is_visible object="remote"/>
        <pick object="remote"/>
      </IfThenElse>
    </Sequence>
  </BehaviorTree>
  <TreeNodesModel>
    <Condition ID="is_open"><input_port name="target"/></Condition>
    <Condition ID="is_on"><input_port name="target"/></Condition>
    <Condition ID="is_visible"><input_port name="object"/></Condition>
    <Action ID="close"><input_port name="target"/></Action>
    <Action ID="switch_on"><input_port name="target"/></Action>
    <Action ID="pick"><input_port name="object"/></Action>
    <Action ID="say"><input_port name="text"/></Action>
  </TreeNodesModel>
</root>
