{ include("nowhere.asl") }
// expected-error@-1:11 {{cannot find the included file 'nowhere.asl'}}
// expected-note@* {{looked in: }}
{ include("$jason/test/jason/inc/test_assert.asl") }
// expected-error@-1:11 {{cannot find the included file '$jason/test/jason/inc/test_assert.asl'}}
// expected-note@* {{names a file inside a Jason or JaCaMo package}}
{ include("$jacamo/templates/common-cartago.asl") }
// expected-warning@-1:11 {{the JaCaMo file '$jacamo/templates/common-cartago.asl' is left out}}
// expected-note@* {{as if the include were empty}}
{ include("$moiseJar/asl/org-obedient.asl") }
// expected-warning@-1:11 {{the JaCaMo file '$moiseJar/asl/org-obedient.asl' is left out}}
// expected-note@* {{as if the include were empty}}
