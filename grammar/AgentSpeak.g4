// AgentSpeak as Jason (3.x) accepts it, plus aslc's interface files (.asi).
//
// The parser is driven one top-level item at a time (see frontend/Parser.cpp):
// `item` and `interfaceDecl` are the entry rules, so a syntax error is
// confined to the belief, rule, goal, plan or directive it occurs in.
// Everything Jason parses must parse here; what the embedded profile cannot
// compile is rejected later, by the profile check, with a reason.
grammar AgentSpeak;

// ---------------------------------------------------------------- agent files

agent : item* EOF ;

item
  : directive
  | initialGoal
  | plan
  | beliefOrRule
  ;

// `{ include("f.asl") }`, `{ begin namespace(ns) }` ... `{ end }`.
// Begin and end are separate items; the AST builder pairs them.
directive
  : '{' BEGIN literal '}'   # beginDirective
  | '{' END '}'             # endDirective
  | '{' literal '}'         # simpleDirective
  ;

initialGoal : '!' literal '.' ;

beliefOrRule : literal (':-' logExpr)? '.' ;

// Jason-ER: a goal condition `<: c` and sub-plans `{ plans }` after the '.'.
// A '{' after the '.' opens sub-plans only if a plan (or '}') follows, so a
// directive may still come next.
plan
  : ('@' label=planLabel)? trigger (':' planContext)? ('<:' goalCondition=logExpr)? ('<-' body)? '.' subPlans?
  ;
subPlans : '{' plan* '}' ;

// `@name`, `@name[annots]`, or `@[annots]` (Jason then makes up a name);
// in plan terms also a variable (`{ @L +!g <- b }`).
planLabel : literal | annotations ;

trigger : op=('+' | '-' | '^') kind=('!' | '?')? literal ;

// Not named `context`: that clashes with a parameter of ANTLR's C++ runtime.
planContext : logExpr ;

// ---------------------------------------------------------------- plan bodies

// As Jason's plan_body: formulas separated by ';', a ';' allowed at the end
// (`.print(a); .`), and after the '}' of an if/while/for the ';' may be
// left out.
body : segment (';' segment)* ';'? ;

segment
  : controlFormula+ formula?
  | formula
  ;

controlFormula
  : IF '(' logExpr ')' block elifBranch* elseBranch?   # ifFormula
  | WHILE '(' logExpr ')' block                        # whileFormula
  | FOR '(' logExpr ')' block                          # forFormula
  ;

elifBranch : ELIF '(' logExpr ')' block ;
elseBranch : ELSE block ;
block : '{' body? '}' ;

// Fork/join as Jason groups it: `|&|` (join all) binds tighter than `|||`
// (join any); `!a ||| !b |&| !c` is `!a ||| (!b |&| !c)`.
formula : forkAll ('|||' forkAll)* ;
forkAll : simpleFormula ('|&|' simpleFormula)* ;

// Jason has no two-character belief operators: `-+b`, `++b`, `+<b`, `--b`
// are two tokens (so `3--1` is 3 - -1 in expressions).
simpleFormula
  : op=('!' | '!!') literal                                  # goalFormula
  | '+' op2=('+' | '<' | '>') logExpr                        # addBeliefVariantFormula
  | '-' op2=('+' | '-') logExpr                              # removeBeliefVariantFormula
  | op=('?' | '+' | '-') logExpr                             # prefixedFormula
  | logExpr                                                  # expressionFormula
  | '(' body ')'                                             # bodyFormula
  ;

// ---------------------------------------------------------------- expressions

logExpr : logTerm ('|' logTerm)* ;
logTerm : logFactor ('&' logFactor)* ;
logFactor
  : NOT logFactor   # notExpr
  | relExpr         # relationExpr
  ;

relExpr : arithExpr (op=('<' | '<=' | '>' | '>=' | '==' | '\\==' | '=' | '=..') arithExpr)? ;

arithExpr : arithTerm (addOp arithTerm)* ;
addOp : '+' | '-' ;
arithTerm : arithFactor (mulOp arithFactor)* ;
mulOp : '*' | '/' | DIV | MOD ;
// '**' is right-associative.
arithFactor : arithSimple ('**' arithFactor)? ;

arithSimple
  : NUMBER                  # numberExpr
  | STRING                  # stringExpr
  | op=('-' | '+') arithSimple  # signExpr
  | '(' logExpr ')'         # parenExpr
  | list                    # listExpr
  | planTerm                # planTermExpr
  | literal                 # literalExpr
  ;

// ---------------------------------------------------------------- terms

literal
  : TRUE                                                  # trueLiteral
  | FALSE                                                 # falseLiteral
  | namespacePrefix? neg='~'? functor ('(' terms ')')? annotations?  # structLiteral
  | namespacePrefix? neg='~'? variable annotations?       # varLiteral
  ;

namespacePrefix : (ATOM | variable)? '::' ;

// Jason lets `begin` and `end` name predicates too.
functor : ATOM | QUOTED_ATOM | BEGIN | END ;

variable : VAR | UNNAMEDVAR ;

terms : term (',' term)* ;
term : logExpr ;

// Annotations are a list, tail included (`b[a | T]`, `[| T]`), as in Jason.
annotations : list ;

// List elements exclude top-level '|', '&' and relations, as in Jason:
// `[H | T]` is a head and a tail, never a disjunction. Jason allows a tail
// without elements (`[| T]`).
list : '[' (listElement (',' listElement)*)? ('|' tail=listTail)? ']' ;
listElement : arithExpr ;
listTail : variable | list ;

// `{ +!g : c <- b }` (a plan as a term), `{ h :- b }` (a rule as a term)
// or `{ b1; b2 }` (a body as a term), as Jason's rule_plan_term.
planTerm
  : '{' ('@' label=planLabel)? trigger (':' planContext)? ('<-' body)? '}'   # planTermPlan
  | '{' head=literal ':-' logExpr '}'                                         # planTermRule
  | '{' body? '}'                                                             # planTermBody
  ;

// ---------------------------------------------------------------- interface files

// `action name(type, ...).`, `percept name(type, ...).`, and further
// declarations of the same shape; the keyword is checked by the builder.
// A parameter the C code writes is `out TYPE` (`action lookup(string, out
// int).`), which is no term: the second form, with at least one such
// parameter, so that the two never match the same declaration.
interfaceFile : interfaceDecl* EOF ;
interfaceDecl
  : keyword=ATOM (literal | functor '(' (interfaceParam ',')* outParam (',' interfaceParam)* ')' annotations?) '.'
  ;
interfaceParam : direction=ATOM? typeName=ATOM ;
outParam : direction=ATOM typeName=ATOM ;

// ---------------------------------------------------------------- tokens

NOT   : 'not' ;
DIV   : 'div' ;
MOD   : 'mod' ;
TRUE  : 'true' ;
FALSE : 'false' ;
IF    : 'if' ;
ELIF  : 'elif' ;
ELSE  : 'else' ;
WHILE : 'while' ;
FOR   : 'for' ;
BEGIN : 'begin' ;
END   : 'end' ;

// Punctuation and operators, named so the C++ code can refer to them.
LPAREN      : '(' ;
RPAREN      : ')' ;
LBRACKET    : '[' ;
RBRACKET    : ']' ;
LBRACE      : '{' ;
RBRACE      : '}' ;
COMMA       : ',' ;
DOT         : '.' ;
SEMI        : ';' ;
RULE_ARROW  : ':-' ;
BODY_ARROW  : '<-' ;
GOAL_COND   : '<:' ;
NS_SEP      : '::' ;
COLON       : ':' ;
AT          : '@' ;
TILDE       : '~' ;
BANG_BANG   : '!!' ;
BANG        : '!' ;
QUESTION    : '?' ;
CARET       : '^' ;
PLUS        : '+' ;
MINUS       : '-' ;
FORK_AND    : '|&|' ;
FORK_OR     : '|||' ;
BAR         : '|' ;
AMP         : '&' ;
LE          : '<=' ;
LT          : '<' ;
GE          : '>=' ;
GT          : '>' ;
EQ          : '==' ;
NE          : '\\==' ;
UNIV        : '=..' ;
UNIFY       : '=' ;
POW         : '**' ;
STAR        : '*' ;
SLASH       : '/' ;

// As Jason's NUMBER: `12`, `1.5`, `.5`, `1e3`, `2.5E-3`.
NUMBER : [0-9]+ ('.' [0-9]+)? ([eE] [+-]? [0-9]+)?
       | '.' [0-9]+ ([eE] [+-]? [0-9]+)?
       ;

STRING : '"' (~["\\\r\n] | '\\' ~[\r\n])* '"' ;
UNTERMINATED_STRING : '"' (~["\\\r\n] | '\\' ~[\r\n])* '\\'? ;

// As Jason's: no escapes inside a quoted atom (a backslash is a character).
QUOTED_ATOM : '\'' ~['\r\n]* '\'' ;
UNTERMINATED_QUOTED_ATOM : '\'' ~['\r\n]* ;

// An atom may contain dots (`my.lib.f`); a leading dot names an internal
// action (`.print`).
ATOM : ([a-z] | '.' [a-zA-Z_]) ([a-zA-Z0-9_] | '.' [a-zA-Z0-9_])* ;
VAR : [A-Z] [a-zA-Z0-9_]* ;
UNNAMEDVAR : '_' [a-zA-Z0-9_]* ;

LINE_COMMENT : '//' ~[\r\n]* -> skip ;
BLOCK_COMMENT : '/*' .*? '*/' -> skip ;
UNTERMINATED_COMMENT : '/*' (~'*' | '*'+ ~[*/])* '*'* EOF ;

WS : [ \t\r\n\f]+ -> skip ;
// A UTF-8 byte-order mark (the parser reads bytes, see frontend/Parser.cpp).
BYTE_ORDER_MARK : '\u00EF\u00BB\u00BF' -> skip ;

// Anything else becomes a token the parser reports as an unexpected
// character, so the lexer itself never fails.
ERROR_CHAR : . ;
