<?xml version="1.0"?>
<!-- Keep polishing until it fails, in parallel with talking; delays in simulated time. -->
<root BTCPP_format="4" main_tree_to_execute="Polish">
  <BehaviorTree ID="Polish">
    <Sequence>
      <Delay delay_msec="2"><say text="starting"/></Delay>
      <Parallel success_count="1" failure_count="2">
        <KeepRunningUntilFailure><until_fail/></KeepRunningUntilFailure>
        <Sequence>
          <Sleep msec="3"/>
          <say text="still going"/>
        </Sequence>
      </Parallel>
      <ForceSuccess><look_for object="cloth"/></ForceSuccess>
      <Repeat num_cycles="2"><say text="bye"/></Repeat>
    </Sequence>
  </BehaviorTree>
  <TreeNodesModel>
    <Action ID="until_fail"/>
    <Action ID="look_for"><input_port name="object"/></Action>
    <Action ID="say"><input_port name="text"/></Action>
  </TreeNodesModel>
</root>
