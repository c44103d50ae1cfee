# Semantic analysis and static bounds of the plan library.
aslc_library(aslc_analysis
  Annotations.cpp
  BeliefBounds.cpp
  Bindings.cpp
  Bounds.cpp
  Declarations.cpp
  Explorer.cpp
  GoalRecursion.cpp
  IntentionStarts.cpp
  ForLoops.cpp
  LibraryGoals.cpp
  PlanSteps.cpp
  Program.cpp
  Report.cpp
  RetryCounter.cpp
  RuleDepths.cpp
  Rules.cpp
  Shrinking.cpp
  TermFlows.cpp
  TermWidths.cpp
  ValueDomains.cpp
  NameAndTypeCheck.cpp
  PlanCheck.cpp
  PlanCheckTerms.cpp)
target_link_libraries(aslc_analysis PUBLIC aslc_frontend aslc_support)
