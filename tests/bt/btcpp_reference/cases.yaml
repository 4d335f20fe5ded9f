# BehaviorTree.CPP 4.10's own gtest cases (/work/shared/reference/btcpp/tests), ported:
# the same tree, the same scripted children, the same statuses tick by tick. Each case
# names its gtest case. TestA/TestB/TestC (BT.CPP's counting sync actions) are `a`, `b`,
# `c`; an AsyncActionTest of N ms is a run of RUNNING ticks then SUCCESS ("RRS"); a
# condition the gtest flips between ticks is a condition whose runs give one letter per
# tick. `counts`: how many times each call started (a condition: was evaluated).
# `ticks`: the root's status after each tick. `halted`: calls stopped while running.

- gtest: IfThenElseTest.ConditionTrue_ThenBranch
  node: if_then_else
  xml: <IfThenElse><AlwaysSuccess/><a/><b/></IfThenElse>
  ticks: [SUCCESS]
  counts: {a(): 1, b(): 0}
- gtest: IfThenElseTest.ConditionFalse_ElseBranch
  node: if_then_else
  xml: <IfThenElse><AlwaysFailure/><a/><b/></IfThenElse>
  ticks: [SUCCESS]
  counts: {a(): 0, b(): 1}
- gtest: IfThenElseTest.ConditionFalse_TwoChildren_ReturnsFailure
  node: if_then_else
  xml: <IfThenElse><AlwaysFailure/><a/></IfThenElse>
  ticks: [FAILURE]
  counts: {a(): 0}
- gtest: IfThenElseTest.ThenBranchFails
  node: if_then_else
  xml: <IfThenElse><AlwaysSuccess/><AlwaysFailure/><a/></IfThenElse>
  ticks: [FAILURE]
  counts: {a(): 0}
- gtest: IfThenElseTest.ElseBranchFails
  node: if_then_else
  xml: <IfThenElse><AlwaysFailure/><a/><AlwaysFailure/></IfThenElse>
  ticks: [FAILURE]
  counts: {a(): 0}
- gtest: IfThenElseTest.ConditionRunning
  node: if_then_else
  xml: <IfThenElse><cond/><a/><b/></IfThenElse>
  conditions: [cond]
  runs: {cond(): [R, S]}
  ticks: [RUNNING, SUCCESS]
  counts: {cond(): 2, a(): 1, b(): 0}
- gtest: IfThenElseTest.HaltBehavior
  node: if_then_else
  xml: <IfThenElse><AlwaysSuccess/><a/><b/></IfThenElse>
  ticks: [SUCCESS]
  again: [SUCCESS]
  counts: {a(): 2, b(): 0}

- gtest: WhileDoElseTest.ConditionTrue_DoBranch
  node: while_do_else
  xml: <WhileDoElse><AlwaysSuccess/><a/><b/></WhileDoElse>
  ticks: [SUCCESS]
  counts: {a(): 1, b(): 0}
- gtest: WhileDoElseTest.ConditionFalse_ElseBranch
  node: while_do_else
  xml: <WhileDoElse><AlwaysFailure/><a/><b/></WhileDoElse>
  ticks: [SUCCESS]
  counts: {a(): 0, b(): 1}
- gtest: WhileDoElseTest.ConditionFalse_TwoChildren_ReturnsFailure
  node: while_do_else
  xml: <WhileDoElse><AlwaysFailure/><a/></WhileDoElse>
  ticks: [FAILURE]
  counts: {a(): 0}
- gtest: WhileDoElseTest.DoBranchFails
  node: while_do_else
  xml: <WhileDoElse><AlwaysSuccess/><AlwaysFailure/><a/></WhileDoElse>
  ticks: [FAILURE]
  counts: {a(): 0}
- gtest: WhileDoElseTest.ElseBranchFails
  node: while_do_else
  xml: <WhileDoElse><AlwaysFailure/><a/><AlwaysFailure/></WhileDoElse>
  ticks: [FAILURE]
  counts: {a(): 0}
- gtest: WhileDoElseTest.ConditionChanges_HaltsElse
  node: while_do_else
  xml: <WhileDoElse><toggle/><a/><b/></WhileDoElse>
  conditions: [toggle]
  runs: {toggle(): [F, S]}
  ticks: [SUCCESS]
  counts: {a(): 0, b(): 1}
- gtest: WhileDoElseTest.ConditionChanges_HaltsDo
  node: while_do_else
  xml: <WhileDoElse><toggle/><a/><b/></WhileDoElse>
  conditions: [toggle]
  runs: {toggle(): [S, F]}
  ticks: [SUCCESS]
  counts: {a(): 1, b(): 0}
- gtest: WhileDoElseTest.HaltBehavior
  node: while_do_else
  xml: <WhileDoElse><AlwaysSuccess/><a/><b/></WhileDoElse>
  ticks: [SUCCESS]
  again: [SUCCESS]
  counts: {a(): 2}
- gtest: WhileDoElseTest.ConditionRunning
  node: while_do_else
  xml: <WhileDoElse><cond/><a/><b/></WhileDoElse>
  conditions: [cond]
  runs: {cond(): [R, S]}
  ticks: [RUNNING, SUCCESS]
  counts: {a(): 1, b(): 0}

- gtest: SwitchTest.DefaultCase
  node: switch
  xml: <Switch2 variable="{my_var}" case_1="1" case_2="42"><a/><b/><c/></Switch2>
  runs: {c(): [RS]}
  ticks: [RUNNING, SUCCESS]
  counts: {a(): 0, b(): 0, c(): 1}
- gtest: SwitchTest.Case1
  node: switch
  xml: <Switch2 variable="1" case_1="1" case_2="42"><a/><b/><c/></Switch2>
  runs: {a(): [RS]}
  ticks: [RUNNING, SUCCESS]
  counts: {a(): 1, b(): 0, c(): 0}
- gtest: SwitchTest.Case2
  node: switch
  xml: <Switch2 variable="42" case_1="1" case_2="42"><a/><b/><c/></Switch2>
  runs: {b(): [RS]}
  ticks: [RUNNING, SUCCESS]
  counts: {a(): 0, b(): 1, c(): 0}
- gtest: SwitchTest.CaseNone
  node: switch
  xml: <Switch2 variable="none" case_1="1" case_2="42"><a/><b/><c/></Switch2>
  runs: {c(): [RS]}
  ticks: [RUNNING, SUCCESS]
  counts: {a(): 0, b(): 0, c(): 1}
- gtest: SwitchTest.ActionFailure
  node: switch
  xml: <Switch2 variable="1" case_1="1" case_2="42"><a/><b/><c/></Switch2>
  runs: {a(): [RF]}
  ticks: [RUNNING, FAILURE]
  counts: {a(): 1, b(): 0, c(): 0}

- gtest: Reactive.ReactiveSequence_FirstChildFails
  node: reactive_sequence
  xml: <ReactiveSequence><AlwaysFailure/><a/></ReactiveSequence>
  ticks: [FAILURE]
  counts: {a(): 0}
- gtest: Reactive.ReactiveSequence_HaltOnConditionChange
  node: reactive_sequence
  xml: <ReactiveSequence><dynamic/><tracking/></ReactiveSequence>
  conditions: [dynamic]
  runs: {dynamic(): [S, S, F], tracking(): [RRRRRRRRRS]}
  ticks: [RUNNING, RUNNING, FAILURE]
  counts: {dynamic(): 3, tracking(): 1}
  halted: [tracking()]
- gtest: Reactive.ReactiveFallback_FirstChildSucceeds
  node: reactive_fallback
  xml: <ReactiveFallback><AlwaysSuccess/><a/></ReactiveFallback>
  ticks: [SUCCESS]
  counts: {a(): 0}
- gtest: Reactive.ReactiveFallback_AllChildrenFail
  node: reactive_fallback
  xml: <ReactiveFallback><AlwaysFailure/><AlwaysFailure/><AlwaysFailure/></ReactiveFallback>
  ticks: [FAILURE]
- gtest: Reactive.ReactiveFallback_SecondChildSucceeds
  node: reactive_fallback
  xml: <ReactiveFallback><AlwaysFailure/><a/></ReactiveFallback>
  ticks: [SUCCESS]
  counts: {a(): 1}
- gtest: Reactive.ReactiveSequence_AllChildrenSucceed
  node: reactive_sequence
  xml: <ReactiveSequence><a/><b/><c/></ReactiveSequence>
  ticks: [SUCCESS]
  counts: {a(): 1, b(): 1, c(): 1}
- gtest: Reactive.ReactiveSequence_ReEvaluatesOnEveryTick
  node: reactive_sequence
  xml: <ReactiveSequence><counting/><Sleep msec="1"/></ReactiveSequence>
  conditions: [counting]
  ticks: [RUNNING, SUCCESS]
  counts: {counting(): 2}
- gtest: Decorator.RunOnce
  node: run_once
  xml: <Sequence><RunOnce then_skip="false"><a/></RunOnce><b/></Sequence>
  ticks: [SUCCESS]
  again: [SUCCESS]
  counts: {a(): 1, b(): 2}
- gtest: Decorator.DelayWithXML
  node: delay
  xml: <Delay delay_msec="1"><a/></Delay>
  ticks: [RUNNING, SUCCESS]
  counts: {a(): 1}
- gtest: Decorator.ForceFailure_ChildSuccess
  node: force_success
  xml: <ForceFailure><AlwaysSuccess/></ForceFailure>
  ticks: [FAILURE]
- gtest: Decorator.ForceFailure_ChildFailure
  node: force_success
  xml: <ForceFailure><AlwaysFailure/></ForceFailure>
  ticks: [FAILURE]
- gtest: Decorator.ForceSuccess_ChildFailure
  node: force_success
  xml: <ForceSuccess><AlwaysFailure/></ForceSuccess>
  ticks: [SUCCESS]
- gtest: Decorator.ForceSuccess_ChildSuccess
  node: force_success
  xml: <ForceSuccess><AlwaysSuccess/></ForceSuccess>
  ticks: [SUCCESS]
- gtest: Decorator.Inverter_ChildSuccess
  node: inverter
  xml: <Inverter><AlwaysSuccess/></Inverter>
  ticks: [FAILURE]
- gtest: Decorator.Inverter_ChildFailure
  node: inverter
  xml: <Inverter><AlwaysFailure/></Inverter>
  ticks: [SUCCESS]
- gtest: Decorator.Inverter_InSequence
  node: inverter
  xml: <Sequence><Inverter><AlwaysFailure/></Inverter><a/></Sequence>
  ticks: [SUCCESS]
  counts: {a(): 1}
- gtest: Decorator.KeepRunningUntilFailure
  node: keep_running_until_failure
  xml: <KeepRunningUntilFailure><a/></KeepRunningUntilFailure>
  runs: {a(): [S, S, F]}
  ticks: [RUNNING, RUNNING, FAILURE]
  counts: {a(): 3}
- gtest: RetryTest.RetryTestA
  node: retry
  xml: <RetryUntilSuccessful num_attempts="3"><a/></RetryUntilSuccessful>
  runs: {a(): [F, F, F]}
  ticks: [RUNNING, RUNNING, FAILURE]
  counts: {a(): 3}
- gtest: RepeatTest.RepeatTestA
  node: repeat
  xml: <Repeat num_cycles="3"><a/></Repeat>
  ticks: [RUNNING, RUNNING, SUCCESS]
  counts: {a(): 3}
- gtest: RepeatTestAsync.RepeatTestAsync
  node: repeat
  xml: <Repeat num_cycles="3"><a/></Repeat>
  runs: {a(): [RS]}
  ticks: [RUNNING, RUNNING, RUNNING, SUCCESS]
  counts: {a(): 3}
- gtest: DeadlineTest.DeadlineNotTriggeredTest
  node: timeout
  xml: <Timeout msec="1000"><a/></Timeout>
  runs: {a(): [RS]}
  ticks: [RUNNING, SUCCESS]
  counts: {a(): 1}

- gtest: LoopNode.StaticStringQueue
  node: for_each
  xml: <LoopString queue="hello;world;test" value="{val}"><rec value="{val}"/></LoopString>
  ticks: [RUNNING, RUNNING, RUNNING, SUCCESS]
  counts: {rec(value=hello): 1, rec(value=world): 1, rec(value=test): 1}
- gtest: LoopNode.ChildFailure_StopsLoop
  node: for_each
  xml: <LoopString queue="1;2;3;4;5" value="{val}"><rec value="{val}"/></LoopString>
  runs: {rec(value=3): [F]}
  ticks: [RUNNING, RUNNING, FAILURE]
  counts: {rec(value=1): 1, rec(value=2): 1, rec(value=3): 1, rec(value=4): 0}
- gtest: LoopNode.RestartAfterCompletion
  node: for_each
  xml: <LoopString queue="a;b" value="{val}"><rec value="{val}"/></LoopString>
  ticks: [RUNNING, RUNNING, SUCCESS]
  again: [RUNNING, RUNNING, SUCCESS]
  counts: {rec(value=a): 2, rec(value=b): 2}

- gtest: SimpleSequenceTest.ConditionTrue
  node: sequence
  xml: <Sequence><cond/><act/></Sequence>
  conditions: [cond]
  runs: {act(): [RRS]}
  ticks: [RUNNING, RUNNING, SUCCESS]
  counts: {cond(): 1, act(): 1}
- gtest: SimpleSequenceTest.ConditionTurnToFalse
  node: sequence
  xml: <Sequence><cond/><act/></Sequence>
  conditions: [cond]
  runs: {cond(): [S, F], act(): [RRS]}
  ticks: [RUNNING, RUNNING, SUCCESS]
  counts: {cond(): 1}
- gtest: SequenceTripleActionTest.TripleAction
  node: sequence
  xml: <Sequence><cond/><a1/><a2/><a3/></Sequence>
  conditions: [cond]
  runs: {a1(): [S], a2(): [RRS], a3(): [S]}
  ticks: [RUNNING, RUNNING, SUCCESS]
  counts: {a1(): 1, a2(): 1, a3(): 1}
- gtest: ComplexSequenceTest.ComplexSequenceConditions1ToFalse
  node: reactive_sequence
  xml: <ReactiveSequence><Sequence><c1/><c2/></Sequence><act/></ReactiveSequence>
  conditions: [c1, c2]
  runs: {c1(): [S, F], act(): [RRS]}
  ticks: [RUNNING, FAILURE]
  halted: [act()]
- gtest: SimpleFallbackTest.ConditionTrue
  node: fallback
  xml: <Fallback><cond/><act/></Fallback>
  conditions: [cond]
  ticks: [SUCCESS]
  counts: {act(): 0}
- gtest: SimpleFallbackTest.ConditionChangeWhileRunning
  node: fallback
  xml: <Fallback><cond/><act/></Fallback>
  conditions: [cond]
  runs: {cond(): [F, S], act(): [RRS]}
  ticks: [RUNNING, RUNNING, SUCCESS]
  counts: {cond(): 1, act(): 1}
- gtest: ReactiveFallbackTest.Condition1ToTrue
  node: reactive_fallback
  xml: <ReactiveFallback><c1/><c2/><act/></ReactiveFallback>
  conditions: [c1, c2]
  runs: {c1(): [F, S], c2(): [F], act(): [RRS]}
  ticks: [RUNNING, SUCCESS]
  halted: [act()]
- gtest: ReactiveFallbackTest.Condition2ToTrue
  node: reactive_fallback
  xml: <ReactiveFallback><c1/><c2/><act/></ReactiveFallback>
  conditions: [c1, c2]
  runs: {c1(): [F], c2(): [F, S], act(): [RRS]}
  ticks: [RUNNING, SUCCESS]
  halted: [act()]
- gtest: ComplexFallbackWithMemoryTest.Action1Failed
  node: fallback
  xml: <Fallback><Fallback><c1/><c2/></Fallback><Fallback><a1/><a2/></Fallback></Fallback>
  conditions: [c1, c2]
  runs: {c1(): [F], c2(): [F], a1(): [RF], a2(): [RS]}
  ticks: [RUNNING, RUNNING, SUCCESS]
  counts: {a1(): 1, a2(): 1}
- gtest: SimpleParallelTest.ConditionsTrue
  node: parallel
  xml: >-
    <Parallel success_count="4" failure_count="1"><c1/><c2/><a1/><a2/></Parallel>
  conditions: [c1, c2]
  runs: {a1(): [RS], a2(): [RRS]}
  ticks: [RUNNING, RUNNING, SUCCESS]
  counts: {c1(): 1, c2(): 1, a1(): 1, a2(): 1}
- gtest: SimpleParallelTest.Threshold_3
  node: parallel
  xml: >-
    <Parallel success_count="3" failure_count="2"><c1/><c2/><a1/><a2/></Parallel>
  conditions: [c1, c2]
  runs: {a1(): [RS], a2(): [RRRRS]}
  ticks: [RUNNING, SUCCESS]
  halted: [a2()]

# Cases of features diagbt refuses: the refusal, with the reason and the line.
- gtest: Reactive.Issue587
  refused: <Sequence><Script code="test := false"/><AlwaysSuccess/></Sequence>
  message: "BT.CPP scripting is not supported"
- gtest: PreconditionsDecorator.Integers
  refused: <Precondition if="A==1" else="FAILURE"><AlwaysSuccess/></Precondition>
  message: "Precondition's `if` is a script"
- gtest: SkippingLogic.Sequence
  refused: <Sequence><AlwaysSuccess _skipIf="A!=1"/></Sequence>
  message: "_skipIf \\(BT.CPP scripting\\) is not supported"
- gtest: LoopNode.DynamicQueueFromBlackboard
  refused: <LoopString queue="{my_queue}" value="{v}"><AlwaysSuccess/></LoopString>
  message: "a queue read from the blackboard is not supported"
- gtest: LoopNode.StaticIntQueue
  refused: <LoopInt queue="1;2;3" value="{v}"><AlwaysSuccess/></LoopInt>
  message: "only LoopString loops are supported"
- gtest: LoopNode.EmptyQueue_ReturnsFailure
  refused: <LoopString queue="" if_empty="FAILURE" value="{v}"><AlwaysSuccess/></LoopString>
  message: "only if_empty=\"SUCCESS\" is supported"
- gtest: IfThenElseTest.InvalidChildCount_One
  refused: <IfThenElse><AlwaysSuccess/></IfThenElse>
  message: "2 or 3 children"
- gtest: WhileDoElseTest.InvalidChildCount_Four
  refused: <WhileDoElse><AlwaysSuccess/><a/><b/><c/></WhileDoElse>
  message: "2 or 3 children"
