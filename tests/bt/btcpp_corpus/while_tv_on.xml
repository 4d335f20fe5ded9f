<?xml version="1.0"?>
<!-- While the tv is on, wait beside it; when it goes off, tidy up (WhileDoElse). -->
<root BTCPP_format="4" main_tree_to_execute="Watch">
  <BehaviorTree ID="Watch">
    <Sequence>
      <WhileDoElse>
        <is_on target="tv"/>
        <wait seconds="5"/>
        <SubTree ID="Tidy" place="coffee_table"/>
      </WhileDoElse>
      <say text="done"/>
    </Sequence>
  </BehaviorTree>
  <BehaviorTree ID="Tidy">
    <Sequence>
      <go_to target="{place}"/>
      <RunOnce then_skip="false"><say text="tidying"/></RunOnce>
      <pick object="cup"/>
    </Sequence>
  </BehaviorTree>
  <TreeNodesModel>
    <SubTree ID="Tidy"><input_port name="place" type="place"/></SubTree>
    <Condition ID="is_on"><input_port name="target"/></Condition>
    <Action ID="wait"><input_port name="seconds"/></Action>
    <Action ID="go_to"><input_port name="target"/></Action>
    <Action ID="pick"><input_port name="object"/></Action>
    <Action ID="say"><input_port name="text"/></Action>
  </TreeNodesModel>
</root>
