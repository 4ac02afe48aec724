; Domain learned by symbolic.operators from binarised Relational DeepSym symbols.
; 4 object-symbol bits, 4 relation heads, 64 operators.
; Predicates: (b<i> ?a) = object-symbol bit i of ?a is on;
;             (r<h> ?a ?b) = relation head h holds from ?a to ?b.
; Actions: pick ?x at grasp offset g, release on ?y at release offset r; the name
;   carries the offsets to execute (gm1 = -1); other offsets it stands for are listed.
;   support = training transitions in the tree leaf, p = share with exactly these effects.
(define (domain learned-domain)
 (:requirements :strips :typing :negative-preconditions :equality :conditional-effects :existential-preconditions)
 (:types block)
 (:predicates 
             (b0 ?a - block)  ; object-symbol bit 0 is on (?a)
             (b1 ?a - block)  ; object-symbol bit 1 is on (?a)
             (b2 ?a - block)  ; object-symbol bit 2 is on (?a)
             (b3 ?a - block)  ; object-symbol bit 3 is on (?a)
             (r0 ?a - block ?b - block)  ; relation head 0 holds (?a, ?b)
             (r1 ?a - block ?b - block)  ; relation head 1 holds (?a, ?b)
             (r2 ?a - block ?b - block)  ; relation head 2 holds (?a, ?b)
             (r3 ?a - block ?b - block)  ; relation head 3 holds (?a, ?b)
 )
 ; pick-place-g0-r1-leaf1-ctx1: execute with g=0 r=1; stands for offsets (g=0,r=1) (g=-1,r=0) (g=0,r=-1)
 ;   support=1003 p=0.8294 lifted effects=1
 ;   other outcomes: 0.058:{-}, 0.045:{(r0 ?x ?y) (not (r1 ?x ?y)) (not (r3 ?x ?y))}, 0.043:{-} ...
 (:action pick-place-g0-r1-leaf1-ctx1
  :parameters ( ?x - block ?y - block)
  :precondition (and (not (= ?x ?y)) (b0 ?x) (not (r0 ?x ?y)) (not (r1 ?x ?x)) (r1 ?y ?y) (not (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r0 ?x ?z)))) (not (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r0 ?z ?x)))) (not (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r0 ?z ?y)))))
  :effect (and (r0 ?x ?y) (not (r3 ?x ?y))(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (not (r0 ?y ?z)) (not (r0 ?z ?y)) (not (r1 ?x ?z)) (not (r3 ?x ?z))) (not (r0 ?x ?z))))(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (not (r0 ?y ?z)) (not (r0 ?z ?y)) (not (r1 ?x ?z)) (not (r3 ?x ?z))) (r1 ?x ?z)))(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (not (r0 ?y ?z)) (not (r0 ?z ?y)) (not (r1 ?x ?z)) (not (r3 ?x ?z))) (r3 ?x ?z)))))
 ; pick-place-g0-r1-leaf1-ctx2: execute with g=0 r=1; stands for offsets (g=0,r=1) (g=-1,r=0) (g=0,r=-1)
 ;   support=239 p=0.8294 lifted effects=1
 ;   other outcomes: 0.058:{-}, 0.045:{(r0 ?x ?y) (not (r1 ?x ?y)) (not (r3 ?x ?y))}, 0.043:{-} ...
 (:action pick-place-g0-r1-leaf1-ctx2
  :parameters ( ?x - block ?y - block)
  :precondition (and (not (= ?x ?y)) (b0 ?x) (not (r0 ?x ?y)) (not (r1 ?x ?x)) (r1 ?y ?y) (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r0 ?x ?z))) (not (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r0 ?z ?x)))) (not (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r0 ?z ?y)))))
  :effect (and (r0 ?x ?y) (not (r3 ?x ?y))(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (not (r0 ?y ?z)) (not (r0 ?z ?y)) (not (r1 ?x ?z)) (not (r3 ?x ?z))) (not (r0 ?x ?z))))(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (not (r0 ?y ?z)) (not (r0 ?z ?y)) (not (r1 ?x ?z)) (not (r3 ?x ?z))) (r1 ?x ?z)))(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (not (r0 ?y ?z)) (not (r0 ?z ?y)) (not (r1 ?x ?z)) (not (r3 ?x ?z))) (r3 ?x ?z)))))
 ; pick-place-g0-r1-leaf1-ctx3: execute with g=0 r=1; stands for offsets (g=0,r=1) (g=-1,r=0) (g=0,r=-1)
 ;   support=144 p=0.8294 lifted effects=1
 ;   other outcomes: 0.058:{-}, 0.045:{(r0 ?x ?y) (not (r1 ?x ?y)) (not (r3 ?x ?y))}, 0.043:{-} ...
 (:action pick-place-g0-r1-leaf1-ctx3
  :parameters ( ?x - block ?y - block)
  :precondition (and (not (= ?x ?y)) (b0 ?x) (not (r0 ?x ?y)) (not (r1 ?x ?x)) (r1 ?y ?y) (not (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r0 ?z ?x)))) (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r0 ?z ?y))))
  :effect (and (r0 ?x ?y) (not (r3 ?x ?y))(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (not (r0 ?y ?z)) (not (r0 ?z ?y)) (not (r1 ?x ?z)) (not (r3 ?x ?z))) (not (r0 ?x ?z))))(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (not (r0 ?y ?z)) (not (r0 ?z ?y)) (not (r1 ?x ?z)) (not (r3 ?x ?z))) (r1 ?x ?z)))(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (not (r0 ?y ?z)) (not (r0 ?z ?y)) (not (r1 ?x ?z)) (not (r3 ?x ?z))) (r3 ?x ?z)))))
 ; pick-place-g0-r1-leaf1-ctx4: execute with g=0 r=1; stands for offsets (g=0,r=1) (g=-1,r=0) (g=0,r=-1)
 ;   support=74 p=0.8294 lifted effects=1
 ;   other outcomes: 0.058:{-}, 0.045:{(r0 ?x ?y) (not (r1 ?x ?y)) (not (r3 ?x ?y))}, 0.043:{-} ...
 (:action pick-place-g0-r1-leaf1-ctx4
  :parameters ( ?x - block ?y - block)
  :precondition (and (not (= ?x ?y)) (b0 ?x) (not (r0 ?x ?y)) (not (r1 ?x ?x)) (r1 ?y ?y) (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r0 ?z ?x))) (not (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r1 ?z ?x)))))
  :effect (and (r0 ?x ?y) (not (r3 ?x ?y))(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (not (r0 ?y ?z)) (not (r0 ?z ?y)) (not (r1 ?x ?z)) (not (r3 ?x ?z))) (not (r0 ?x ?z))))(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (not (r0 ?y ?z)) (not (r0 ?z ?y)) (not (r1 ?x ?z)) (not (r3 ?x ?z))) (r1 ?x ?z)))(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (not (r0 ?y ?z)) (not (r0 ?z ?y)) (not (r1 ?x ?z)) (not (r3 ?x ?z))) (r3 ?x ?z)))))
 ; pick-place-g0-r1-leaf1-ctx5: execute with g=0 r=1; stands for offsets (g=0,r=1) (g=-1,r=0) (g=0,r=-1)
 ;   support=158 p=0.8294 lifted effects=1
 ;   other outcomes: 0.058:{-}, 0.045:{(r0 ?x ?y) (not (r1 ?x ?y)) (not (r3 ?x ?y))}, 0.043:{-} ...
 (:action pick-place-g0-r1-leaf1-ctx5
  :parameters ( ?x - block ?y - block)
  :precondition (and (not (= ?x ?y)) (b0 ?x) (not (r0 ?x ?y)) (not (r1 ?x ?x)) (r1 ?y ?y) (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r0 ?z ?x))) (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r1 ?z ?x))))
  :effect (and (r0 ?x ?y) (not (r3 ?x ?y))(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (not (r0 ?y ?z)) (not (r0 ?z ?y)) (not (r1 ?x ?z)) (not (r3 ?x ?z))) (not (r0 ?x ?z))))(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (not (r0 ?y ?z)) (not (r0 ?z ?y)) (not (r1 ?x ?z)) (not (r3 ?x ?z))) (r1 ?x ?z)))(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (not (r0 ?y ?z)) (not (r0 ?z ?y)) (not (r1 ?x ?z)) (not (r3 ?x ?z))) (r3 ?x ?z)))))
 ; pick-place-g0-r1-leaf2-ctx1: execute with g=0 r=1; stands for offsets (g=0,r=1) (g=-1,r=0) (g=0,r=-1)
 ;   support=61 p=0.7536 lifted effects=1
 ;   other outcomes: 0.082:{(r0 ?x ?y) (not (r3 ?x ?y))}, 0.040:{-}, 0.036:{(r3 ?y ?x)} ...
 (:action pick-place-g0-r1-leaf2-ctx1
  :parameters ( ?x - block ?y - block)
  :precondition (and (not (= ?x ?y)) (b0 ?x) (not (r0 ?y ?x)) (not (r1 ?y ?y)) (r3 ?x ?y) (not (r3 ?y ?x)) (not (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r0 ?y ?z)))) (not (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r0 ?z ?x)))) (not (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r0 ?z ?y)))))
  :effect (and (r0 ?x ?y) (not (r1 ?x ?y)) (not (r3 ?x ?y))(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (not (r0 ?y ?z)) (not (r0 ?z ?y)) (not (r1 ?x ?z)) (not (r3 ?x ?z))) (not (r0 ?x ?z))))(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (not (r0 ?y ?z)) (not (r0 ?z ?y)) (not (r1 ?x ?z)) (not (r3 ?x ?z))) (r1 ?x ?z)))(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (not (r0 ?y ?z)) (not (r0 ?z ?y)) (not (r1 ?x ?z)) (not (r3 ?x ?z))) (r3 ?x ?z)))))
 ; pick-place-g0-r1-leaf2-ctx2: execute with g=0 r=1; stands for offsets (g=0,r=1) (g=-1,r=0) (g=0,r=-1)
 ;   support=899 p=0.7536 lifted effects=1
 ;   other outcomes: 0.082:{(r0 ?x ?y) (not (r3 ?x ?y))}, 0.040:{-}, 0.036:{(r3 ?y ?x)} ...
 (:action pick-place-g0-r1-leaf2-ctx2
  :parameters ( ?x - block ?y - block)
  :precondition (and (not (= ?x ?y)) (b0 ?x) (not (r0 ?y ?x)) (not (r1 ?y ?y)) (r3 ?x ?y) (r3 ?y ?x) (not (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r0 ?y ?z)))) (not (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r0 ?z ?x)))) (not (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r0 ?z ?y)))))
  :effect (and (r0 ?x ?y) (not (r1 ?x ?y)) (not (r3 ?x ?y))(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (not (r0 ?y ?z)) (not (r0 ?z ?y)) (not (r1 ?x ?z)) (not (r3 ?x ?z))) (not (r0 ?x ?z))))(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (not (r0 ?y ?z)) (not (r0 ?z ?y)) (not (r1 ?x ?z)) (not (r3 ?x ?z))) (r1 ?x ?z)))(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (not (r0 ?y ?z)) (not (r0 ?z ?y)) (not (r1 ?x ?z)) (not (r3 ?x ?z))) (r3 ?x ?z)))))
 ; pick-place-g0-r1-leaf2-ctx3: execute with g=0 r=1; stands for offsets (g=0,r=1) (g=-1,r=0) (g=0,r=-1)
 ;   support=143 p=0.7536 lifted effects=1
 ;   other outcomes: 0.082:{(r0 ?x ?y) (not (r3 ?x ?y))}, 0.040:{-}, 0.036:{(r3 ?y ?x)} ...
 (:action pick-place-g0-r1-leaf2-ctx3
  :parameters ( ?x - block ?y - block)
  :precondition (and (not (= ?x ?y)) (b0 ?x) (not (r0 ?y ?x)) (not (r1 ?y ?y)) (r3 ?x ?y) (not (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r0 ?y ?z)))) (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r0 ?z ?x))) (not (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r0 ?z ?y)))))
  :effect (and (r0 ?x ?y) (not (r1 ?x ?y)) (not (r3 ?x ?y))(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (not (r0 ?y ?z)) (not (r0 ?z ?y)) (not (r1 ?x ?z)) (not (r3 ?x ?z))) (not (r0 ?x ?z))))(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (not (r0 ?y ?z)) (not (r0 ?z ?y)) (not (r1 ?x ?z)) (not (r3 ?x ?z))) (r1 ?x ?z)))(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (not (r0 ?y ?z)) (not (r0 ?z ?y)) (not (r1 ?x ?z)) (not (r3 ?x ?z))) (r3 ?x ?z)))))
 ; pick-place-g0-r1-leaf2-ctx4: execute with g=0 r=1; stands for offsets (g=0,r=1) (g=-1,r=0) (g=0,r=-1)
 ;   support=354 p=0.7536 lifted effects=1
 ;   other outcomes: 0.082:{(r0 ?x ?y) (not (r3 ?x ?y))}, 0.040:{-}, 0.036:{(r3 ?y ?x)} ...
 (:action pick-place-g0-r1-leaf2-ctx4
  :parameters ( ?x - block ?y - block)
  :precondition (and (not (= ?x ?y)) (b0 ?x) (not (r0 ?y ?x)) (not (r1 ?y ?y)) (r3 ?x ?y) (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r0 ?y ?z))) (not (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r0 ?z ?y)))))
  :effect (and (r0 ?x ?y) (not (r1 ?x ?y)) (not (r3 ?x ?y))(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (not (r0 ?y ?z)) (not (r0 ?z ?y)) (not (r1 ?x ?z)) (not (r3 ?x ?z))) (not (r0 ?x ?z))))(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (not (r0 ?y ?z)) (not (r0 ?z ?y)) (not (r1 ?x ?z)) (not (r3 ?x ?z))) (r1 ?x ?z)))(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (not (r0 ?y ?z)) (not (r0 ?z ?y)) (not (r1 ?x ?z)) (not (r3 ?x ?z))) (r3 ?x ?z)))))
 ; pick-place-g0-r1-leaf3-ctx1: execute with g=0 r=1; stands for offsets (g=0,r=1) (g=-1,r=0) (g=0,r=-1)
 ;   support=222 p=0.6051 lifted effects=1
 ;   other outcomes: 0.297:{-}, 0.070:{(not (r0 ?x ?y)) (r1 ?x ?y) (r3 ?x ?y)}, 0.017:{-} ...
 (:action pick-place-g0-r1-leaf3-ctx1
  :parameters ( ?x - block ?y - block)
  :precondition (and (not (= ?x ?y)) (not (b0 ?x)) (not (b0 ?y)) (not (r1 ?x ?x)) (not (r1 ?x ?y)) (not (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r2 ?z ?x)))))
  :effect (and (not (r0 ?x ?y)) (r1 ?x ?x) (r1 ?x ?y) (r3 ?x ?y)(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (not (r0 ?y ?z)) (not (r0 ?z ?y)) (not (r1 ?x ?z)) (not (r3 ?x ?z))) (not (r0 ?x ?z))))(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (not (r0 ?y ?z)) (not (r0 ?z ?y)) (not (r1 ?x ?z)) (not (r3 ?x ?z))) (r1 ?x ?z)))(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (not (r0 ?y ?z)) (not (r0 ?z ?y)) (not (r1 ?x ?z)) (not (r3 ?x ?z))) (r3 ?x ?z)))))
 ; pick-place-g0-r1-leaf3-ctx2: execute with g=0 r=1; stands for offsets (g=0,r=1) (g=-1,r=0) (g=0,r=-1)
 ;   support=87 p=0.6051 lifted effects=1
 ;   other outcomes: 0.297:{-}, 0.070:{(not (r0 ?x ?y)) (r1 ?x ?y) (r3 ?x ?y)}, 0.017:{-} ...
 (:action pick-place-g0-r1-leaf3-ctx2
  :parameters ( ?x - block ?y - block)
  :precondition (and (not (= ?x ?y)) (not (b0 ?x)) (not (b0 ?y)) (not (r1 ?x ?x)) (not (r1 ?x ?y)) (not (r1 ?y ?y)) (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r2 ?z ?x))))
  :effect (and (not (r0 ?x ?y)) (r1 ?x ?x) (r1 ?x ?y) (r3 ?x ?y)(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (not (r0 ?y ?z)) (not (r0 ?z ?y)) (not (r1 ?x ?z)) (not (r3 ?x ?z))) (not (r0 ?x ?z))))(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (not (r0 ?y ?z)) (not (r0 ?z ?y)) (not (r1 ?x ?z)) (not (r3 ?x ?z))) (r1 ?x ?z)))(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (not (r0 ?y ?z)) (not (r0 ?z ?y)) (not (r1 ?x ?z)) (not (r3 ?x ?z))) (r3 ?x ?z)))))
 ; pick-place-g0-r1-leaf3-ctx3: execute with g=0 r=1; stands for offsets (g=0,r=1) (g=-1,r=0) (g=0,r=-1)
 ;   support=95 p=0.6051 lifted effects=1
 ;   other outcomes: 0.297:{-}, 0.070:{(not (r0 ?x ?y)) (r1 ?x ?y) (r3 ?x ?y)}, 0.017:{-} ...
 (:action pick-place-g0-r1-leaf3-ctx3
  :parameters ( ?x - block ?y - block)
  :precondition (and (not (= ?x ?y)) (not (b0 ?x)) (not (b0 ?y)) (not (r1 ?x ?x)) (not (r1 ?x ?y)) (r1 ?y ?y) (not (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r0 ?z ?x)))) (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r2 ?z ?x))))
  :effect (and (not (r0 ?x ?y)) (r1 ?x ?x) (r1 ?x ?y) (r3 ?x ?y)(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (not (r0 ?y ?z)) (not (r0 ?z ?y)) (not (r1 ?x ?z)) (not (r3 ?x ?z))) (not (r0 ?x ?z))))(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (not (r0 ?y ?z)) (not (r0 ?z ?y)) (not (r1 ?x ?z)) (not (r3 ?x ?z))) (r1 ?x ?z)))(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (not (r0 ?y ?z)) (not (r0 ?z ?y)) (not (r1 ?x ?z)) (not (r3 ?x ?z))) (r3 ?x ?z)))))
 ; pick-place-g0-r1-leaf3-ctx4: execute with g=0 r=1; stands for offsets (g=0,r=1) (g=-1,r=0) (g=0,r=-1)
 ;   support=67 p=0.6051 lifted effects=1
 ;   other outcomes: 0.297:{-}, 0.070:{(not (r0 ?x ?y)) (r1 ?x ?y) (r3 ?x ?y)}, 0.017:{-} ...
 (:action pick-place-g0-r1-leaf3-ctx4
  :parameters ( ?x - block ?y - block)
  :precondition (and (not (= ?x ?y)) (not (b0 ?x)) (not (b0 ?y)) (not (r1 ?x ?x)) (not (r1 ?x ?y)) (r1 ?y ?y) (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r0 ?z ?x))) (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r2 ?z ?x))))
  :effect (and (not (r0 ?x ?y)) (r1 ?x ?x) (r1 ?x ?y) (r3 ?x ?y)(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (not (r0 ?y ?z)) (not (r0 ?z ?y)) (not (r1 ?x ?z)) (not (r3 ?x ?z))) (not (r0 ?x ?z))))(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (not (r0 ?y ?z)) (not (r0 ?z ?y)) (not (r1 ?x ?z)) (not (r3 ?x ?z))) (r1 ?x ?z)))(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (not (r0 ?y ?z)) (not (r0 ?z ?y)) (not (r1 ?x ?z)) (not (r3 ?x ?z))) (r3 ?x ?z)))))
 ; pick-place-g0-r1-leaf4-ctx1: execute with g=0 r=1; stands for offsets (g=0,r=1) (g=-1,r=0) (g=0,r=-1)
 ;   support=128 p=0.9324 lifted effects=1
 ;   other outcomes: 0.045:{-}, 0.018:{-}, 0.005:{(not (r0 ?x ?y)) (r1 ?x ?x) (r1 ?x ?y) (r3 ?x ?y)}
 (:action pick-place-g0-r1-leaf4-ctx1
  :parameters ( ?x - block ?y - block)
  :precondition (and (not (= ?x ?y)) (b0 ?x) (r0 ?x ?y) (not (r1 ?x ?y)) (r1 ?y ?y) (not (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r2 ?z ?x)))))
  :effect (and (r1 ?x ?y)(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (not (r0 ?y ?z)) (not (r0 ?z ?y)) (not (r1 ?x ?z)) (not (r3 ?x ?z))) (not (r0 ?x ?z))))(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (not (r0 ?y ?z)) (not (r0 ?z ?y)) (not (r1 ?x ?z)) (not (r3 ?x ?z))) (r1 ?x ?z)))(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (not (r0 ?y ?z)) (not (r0 ?z ?y)) (not (r1 ?x ?z)) (not (r3 ?x ?z))) (r3 ?x ?z)))))
 ; pick-place-g0-r1-leaf4-ctx2: execute with g=0 r=1; stands for offsets (g=0,r=1) (g=-1,r=0) (g=0,r=-1)
 ;   support=94 p=0.9324 lifted effects=1
 ;   other outcomes: 0.045:{-}, 0.018:{-}, 0.005:{(not (r0 ?x ?y)) (r1 ?x ?x) (r1 ?x ?y) (r3 ?x ?y)}
 (:action pick-place-g0-r1-leaf4-ctx2
  :parameters ( ?x - block ?y - block)
  :precondition (and (not (= ?x ?y)) (b0 ?x) (r0 ?x ?y) (not (r1 ?x ?y)) (r1 ?y ?y) (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r2 ?z ?x))))
  :effect (and (r1 ?x ?y)(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (not (r0 ?y ?z)) (not (r0 ?z ?y)) (not (r1 ?x ?z)) (not (r3 ?x ?z))) (not (r0 ?x ?z))))(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (not (r0 ?y ?z)) (not (r0 ?z ?y)) (not (r1 ?x ?z)) (not (r3 ?x ?z))) (r1 ?x ?z)))(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (not (r0 ?y ?z)) (not (r0 ?z ?y)) (not (r1 ?x ?z)) (not (r3 ?x ?z))) (r3 ?x ?z)))))
 ; pick-place-g0-r0-leaf1-ctx1: execute with g=0 r=0; stands for offsets (g=0,r=0)
 ;   support=1064 p=0.7317 lifted effects=1
 ;   other outcomes: 0.119:{-}, 0.062:{(r0 ?x ?y) (not (r1 ?x ?x)) (not (r3 ?x ?y))}, 0.035:{(not (r1 ?x ?x))} ...
 (:action pick-place-g0-r0-leaf1-ctx1
  :parameters ( ?x - block ?y - block)
  :precondition (and (not (= ?x ?y)) (not (b0 ?x)) (not (r0 ?y ?x)) (r1 ?x ?x) (not (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r0 ?z ?x)))) (not (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r0 ?z ?y)))))
  :effect (and (r0 ?x ?y) (not (r1 ?x ?x)) (not (r1 ?x ?y)) (not (r3 ?x ?y))(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (not (r0 ?z ?x)) (r3 ?x ?z) (not (r3 ?y ?z))) (r0 ?x ?z)))(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (not (r0 ?z ?x)) (r3 ?x ?z) (not (r3 ?y ?z))) (not (r3 ?x ?z))))))
 ; pick-place-g0-r0-leaf1-ctx2: execute with g=0 r=0; stands for offsets (g=0,r=0)
 ;   support=84 p=0.7317 lifted effects=1
 ;   other outcomes: 0.119:{-}, 0.062:{(r0 ?x ?y) (not (r1 ?x ?x)) (not (r3 ?x ?y))}, 0.035:{(not (r1 ?x ?x))} ...
 (:action pick-place-g0-r0-leaf1-ctx2
  :parameters ( ?x - block ?y - block)
  :precondition (and (not (= ?x ?y)) (b0 ?x) (not (r0 ?y ?x)) (r1 ?x ?x) (not (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r0 ?z ?x)))) (not (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r0 ?z ?y)))))
  :effect (and (r0 ?x ?y) (not (r1 ?x ?x)) (not (r1 ?x ?y)) (not (r3 ?x ?y))(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (not (r0 ?z ?x)) (r3 ?x ?z) (not (r3 ?y ?z))) (r0 ?x ?z)))(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (not (r0 ?z ?x)) (r3 ?x ?z) (not (r3 ?y ?z))) (not (r3 ?x ?z))))))
 ; pick-place-g0-r0-leaf1-ctx3: execute with g=0 r=0; stands for offsets (g=0,r=0)
 ;   support=160 p=0.7317 lifted effects=1
 ;   other outcomes: 0.119:{-}, 0.062:{(r0 ?x ?y) (not (r1 ?x ?x)) (not (r3 ?x ?y))}, 0.035:{(not (r1 ?x ?x))} ...
 (:action pick-place-g0-r0-leaf1-ctx3
  :parameters ( ?x - block ?y - block)
  :precondition (and (not (= ?x ?y)) (not (r0 ?y ?x)) (r1 ?x ?x) (not (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r0 ?z ?x)))) (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r0 ?z ?y))))
  :effect (and (r0 ?x ?y) (not (r1 ?x ?x)) (not (r1 ?x ?y)) (not (r3 ?x ?y))(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (not (r0 ?z ?x)) (r3 ?x ?z) (not (r3 ?y ?z))) (r0 ?x ?z)))(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (not (r0 ?z ?x)) (r3 ?x ?z) (not (r3 ?y ?z))) (not (r3 ?x ?z))))))
 ; pick-place-g0-r0-leaf1-ctx4: execute with g=0 r=0; stands for offsets (g=0,r=0)
 ;   support=168 p=0.7317 lifted effects=1
 ;   other outcomes: 0.119:{-}, 0.062:{(r0 ?x ?y) (not (r1 ?x ?x)) (not (r3 ?x ?y))}, 0.035:{(not (r1 ?x ?x))} ...
 (:action pick-place-g0-r0-leaf1-ctx4
  :parameters ( ?x - block ?y - block)
  :precondition (and (not (= ?x ?y)) (not (r0 ?y ?x)) (r1 ?x ?x) (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r0 ?z ?x))))
  :effect (and (r0 ?x ?y) (not (r1 ?x ?x)) (not (r1 ?x ?y)) (not (r3 ?x ?y))(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (not (r0 ?z ?x)) (r3 ?x ?z) (not (r3 ?y ?z))) (r0 ?x ?z)))(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (not (r0 ?z ?x)) (r3 ?x ?z) (not (r3 ?y ?z))) (not (r3 ?x ?z))))))
 ; pick-place-g0-r0-leaf2-ctx1: execute with g=0 r=0; stands for offsets (g=0,r=0)
 ;   support=721 p=0.7647 lifted effects=1
 ;   other outcomes: 0.138:{(r0 ?x ?y) (not (r3 ?x ?y))}, 0.034:{-}, 0.029:{-} ...
 (:action pick-place-g0-r0-leaf2-ctx1
  :parameters ( ?x - block ?y - block)
  :precondition (and (not (= ?x ?y)) (not (r0 ?x ?y)) (not (r1 ?x ?x)) (r3 ?y ?x) (not (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r0 ?x ?z)))) (not (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r0 ?z ?x)))) (not (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r0 ?z ?y)))))
  :effect (and (r0 ?x ?y) (not (r1 ?x ?y)) (not (r3 ?x ?y))(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (not (r0 ?z ?x)) (r3 ?x ?z) (not (r3 ?y ?z))) (r0 ?x ?z)))(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (not (r0 ?z ?x)) (r3 ?x ?z) (not (r3 ?y ?z))) (not (r3 ?x ?z))))))
 ; pick-place-g0-r0-leaf2-ctx2: execute with g=0 r=0; stands for offsets (g=0,r=0)
 ;   support=92 p=0.7647 lifted effects=1
 ;   other outcomes: 0.138:{(r0 ?x ?y) (not (r3 ?x ?y))}, 0.034:{-}, 0.029:{-} ...
 (:action pick-place-g0-r0-leaf2-ctx2
  :parameters ( ?x - block ?y - block)
  :precondition (and (not (= ?x ?y)) (not (r0 ?x ?y)) (not (r1 ?x ?x)) (r3 ?y ?x) (not (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r0 ?x ?z)))) (not (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r0 ?z ?x)))) (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r0 ?z ?y))))
  :effect (and (r0 ?x ?y) (not (r1 ?x ?y)) (not (r3 ?x ?y))(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (not (r0 ?z ?x)) (r3 ?x ?z) (not (r3 ?y ?z))) (r0 ?x ?z)))(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (not (r0 ?z ?x)) (r3 ?x ?z) (not (r3 ?y ?z))) (not (r3 ?x ?z))))))
 ; pick-place-g0-r0-leaf2-ctx3: execute with g=0 r=0; stands for offsets (g=0,r=0)
 ;   support=121 p=0.7647 lifted effects=1
 ;   other outcomes: 0.138:{(r0 ?x ?y) (not (r3 ?x ?y))}, 0.034:{-}, 0.029:{-} ...
 (:action pick-place-g0-r0-leaf2-ctx3
  :parameters ( ?x - block ?y - block)
  :precondition (and (not (= ?x ?y)) (not (r0 ?x ?y)) (not (r1 ?x ?x)) (r3 ?y ?x) (not (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r0 ?x ?z)))) (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r0 ?z ?x))))
  :effect (and (r0 ?x ?y) (not (r1 ?x ?y)) (not (r3 ?x ?y))(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (not (r0 ?z ?x)) (r3 ?x ?z) (not (r3 ?y ?z))) (r0 ?x ?z)))(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (not (r0 ?z ?x)) (r3 ?x ?z) (not (r3 ?y ?z))) (not (r3 ?x ?z))))))
 ; pick-place-g0-r0-leaf2-ctx4: execute with g=0 r=0; stands for offsets (g=0,r=0)
 ;   support=324 p=0.7647 lifted effects=1
 ;   other outcomes: 0.138:{(r0 ?x ?y) (not (r3 ?x ?y))}, 0.034:{-}, 0.029:{-} ...
 (:action pick-place-g0-r0-leaf2-ctx4
  :parameters ( ?x - block ?y - block)
  :precondition (and (not (= ?x ?y)) (not (r0 ?x ?y)) (not (r1 ?x ?x)) (r3 ?y ?x) (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r0 ?x ?z))))
  :effect (and (r0 ?x ?y) (not (r1 ?x ?y)) (not (r3 ?x ?y))(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (not (r0 ?z ?x)) (r3 ?x ?z) (not (r3 ?y ?z))) (r0 ?x ?z)))(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (not (r0 ?z ?x)) (r3 ?x ?z) (not (r3 ?y ?z))) (not (r3 ?x ?z))))))
 ; put-down-gm1-leaf1-ctx1: execute with g=-1 r=2; stands for offsets (g=-1,r=2) (g=1,r=2)
 ;   support=339 p=0.9846 lifted effects=3
 ;   other outcomes: 0.007:{-}, 0.007:{(r1 ?x ?x)}, 0.001:{(not (r1 ?x ?x))}
 (:action put-down-gm1-leaf1-ctx1
  :parameters ( ?x - block)
  :precondition (and (b0 ?x) (exists (?z - block)
 (and (not (= ?z ?x)) (r0 ?x ?z))) (not (exists (?z - block)
 (and (not (= ?z ?x)) (r0 ?z ?x)))) (not (exists (?z - block)
 (and (not (= ?z ?x)) (r1 ?x ?z)))))
  :effect (and(forall (?z - block) (when (and (not (= ?z ?x)) (not (r1 ?x ?z)) (not (r3 ?x ?z))) (not (r0 ?x ?z))))(forall (?z - block) (when (and (not (= ?z ?x)) (not (r1 ?x ?z)) (not (r3 ?x ?z))) (r1 ?x ?z)))(forall (?z - block) (when (and (not (= ?z ?x)) (not (r1 ?x ?z)) (not (r3 ?x ?z))) (r3 ?x ?z)))(forall (?z - block) (when (and (not (= ?z ?x)) (r0 ?x ?z) (not (r0 ?z ?x)) (r1 ?x ?z) (not (r3 ?x ?z))) (not (r0 ?x ?z))))(forall (?z - block) (when (and (not (= ?z ?x)) (r0 ?x ?z) (not (r0 ?z ?x)) (r1 ?x ?z) (not (r3 ?x ?z))) (r3 ?x ?z)))(forall (?z - block ?w - block) (when (and (not (= ?z ?x)) (not (= ?w ?x)) (not (= ?w ?z)) (r0 ?x ?w) (r0 ?z ?w) (r1 ?z ?w) (not (r1 ?z ?x)) (not (r3 ?z ?w))) (not (r0 ?z ?w))))(forall (?z - block ?w - block) (when (and (not (= ?z ?x)) (not (= ?w ?x)) (not (= ?w ?z)) (r0 ?x ?w) (r0 ?z ?w) (r1 ?z ?w) (not (r1 ?z ?x)) (not (r3 ?z ?w))) (r3 ?z ?w)))))
 ; put-down-gm1-leaf1-ctx2: execute with g=-1 r=2; stands for offsets (g=-1,r=2) (g=1,r=2)
 ;   support=883 p=0.9846 lifted effects=3
 ;   other outcomes: 0.007:{-}, 0.007:{(r1 ?x ?x)}, 0.001:{(not (r1 ?x ?x))}
 (:action put-down-gm1-leaf1-ctx2
  :parameters ( ?x - block)
  :precondition (and (b0 ?x) (exists (?z - block)
 (and (not (= ?z ?x)) (r0 ?x ?z))) (not (exists (?z - block)
 (and (not (= ?z ?x)) (r0 ?z ?x)))) (exists (?z - block)
 (and (not (= ?z ?x)) (r1 ?x ?z))))
  :effect (and(forall (?z - block) (when (and (not (= ?z ?x)) (not (r1 ?x ?z)) (not (r3 ?x ?z))) (not (r0 ?x ?z))))(forall (?z - block) (when (and (not (= ?z ?x)) (not (r1 ?x ?z)) (not (r3 ?x ?z))) (r1 ?x ?z)))(forall (?z - block) (when (and (not (= ?z ?x)) (not (r1 ?x ?z)) (not (r3 ?x ?z))) (r3 ?x ?z)))(forall (?z - block) (when (and (not (= ?z ?x)) (r0 ?x ?z) (not (r0 ?z ?x)) (r1 ?x ?z) (not (r3 ?x ?z))) (not (r0 ?x ?z))))(forall (?z - block) (when (and (not (= ?z ?x)) (r0 ?x ?z) (not (r0 ?z ?x)) (r1 ?x ?z) (not (r3 ?x ?z))) (r3 ?x ?z)))(forall (?z - block ?w - block) (when (and (not (= ?z ?x)) (not (= ?w ?x)) (not (= ?w ?z)) (r0 ?x ?w) (r0 ?z ?w) (r1 ?z ?w) (not (r1 ?z ?x)) (not (r3 ?z ?w))) (not (r0 ?z ?w))))(forall (?z - block ?w - block) (when (and (not (= ?z ?x)) (not (= ?w ?x)) (not (= ?w ?z)) (r0 ?x ?w) (r0 ?z ?w) (r1 ?z ?w) (not (r1 ?z ?x)) (not (r3 ?z ?w))) (r3 ?z ?w)))))
 ; put-down-gm1-leaf1-ctx3: execute with g=-1 r=2; stands for offsets (g=-1,r=2) (g=1,r=2)
 ;   support=271 p=0.9846 lifted effects=3
 ;   other outcomes: 0.007:{-}, 0.007:{(r1 ?x ?x)}, 0.001:{(not (r1 ?x ?x))}
 (:action put-down-gm1-leaf1-ctx3
  :parameters ( ?x - block)
  :precondition (and (b0 ?x) (exists (?z - block)
 (and (not (= ?z ?x)) (r0 ?x ?z))) (exists (?z - block)
 (and (not (= ?z ?x)) (r0 ?z ?x))))
  :effect (and(forall (?z - block) (when (and (not (= ?z ?x)) (not (r1 ?x ?z)) (not (r3 ?x ?z))) (not (r0 ?x ?z))))(forall (?z - block) (when (and (not (= ?z ?x)) (not (r1 ?x ?z)) (not (r3 ?x ?z))) (r1 ?x ?z)))(forall (?z - block) (when (and (not (= ?z ?x)) (not (r1 ?x ?z)) (not (r3 ?x ?z))) (r3 ?x ?z)))(forall (?z - block) (when (and (not (= ?z ?x)) (r0 ?x ?z) (not (r0 ?z ?x)) (r1 ?x ?z) (not (r3 ?x ?z))) (not (r0 ?x ?z))))(forall (?z - block) (when (and (not (= ?z ?x)) (r0 ?x ?z) (not (r0 ?z ?x)) (r1 ?x ?z) (not (r3 ?x ?z))) (r3 ?x ?z)))(forall (?z - block ?w - block) (when (and (not (= ?z ?x)) (not (= ?w ?x)) (not (= ?w ?z)) (r0 ?x ?w) (r0 ?z ?w) (r1 ?z ?w) (not (r1 ?z ?x)) (not (r3 ?z ?w))) (not (r0 ?z ?w))))(forall (?z - block ?w - block) (when (and (not (= ?z ?x)) (not (= ?w ?x)) (not (= ?w ?z)) (r0 ?x ?w) (r0 ?z ?w) (r1 ?z ?w) (not (r1 ?z ?x)) (not (r3 ?z ?w))) (r3 ?z ?w)))))
 ; pick-place-gm1-rm1-leaf1-ctx1: execute with g=-1 r=-1; stands for offsets (g=-1,r=-1) (g=1,r=1)
 ;   support=1206 p=0.8609 lifted effects=0
 ;   other outcomes: 0.067:{(r0 ?x ?y) (not (r3 ?x ?y))}, 0.028:{-}, 0.025:{-} ...
 (:action pick-place-gm1-rm1-leaf1-ctx1
  :parameters ( ?x - block ?y - block)
  :precondition (and (not (= ?x ?y)) (b0 ?x) (not (r1 ?x ?x)) (r3 ?x ?y) (r3 ?y ?x) (not (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r0 ?x ?z)))) (not (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r0 ?y ?z)))) (not (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r0 ?z ?x)))) (not (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r0 ?z ?y)))))
  :effect (and (r0 ?x ?y) (not (r1 ?x ?y)) (not (r3 ?x ?y))))
 ; pick-place-gm1-rm1-leaf1-ctx2: execute with g=-1 r=-1; stands for offsets (g=-1,r=-1) (g=1,r=1)
 ;   support=175 p=0.8609 lifted effects=0
 ;   other outcomes: 0.067:{(r0 ?x ?y) (not (r3 ?x ?y))}, 0.028:{-}, 0.025:{-} ...
 (:action pick-place-gm1-rm1-leaf1-ctx2
  :parameters ( ?x - block ?y - block)
  :precondition (and (not (= ?x ?y)) (b0 ?x) (not (r1 ?x ?x)) (r3 ?x ?y) (r3 ?y ?x) (not (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r0 ?x ?z)))) (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r0 ?y ?z))) (not (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r0 ?z ?x)))) (not (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r0 ?z ?y)))))
  :effect (and (r0 ?x ?y) (not (r1 ?x ?y)) (not (r3 ?x ?y))))
 ; pick-place-gm1-rm1-leaf1-ctx3: execute with g=-1 r=-1; stands for offsets (g=-1,r=-1) (g=1,r=1)
 ;   support=221 p=0.8609 lifted effects=0
 ;   other outcomes: 0.067:{(r0 ?x ?y) (not (r3 ?x ?y))}, 0.028:{-}, 0.025:{-} ...
 (:action pick-place-gm1-rm1-leaf1-ctx3
  :parameters ( ?x - block ?y - block)
  :precondition (and (not (= ?x ?y)) (b0 ?x) (not (r1 ?x ?x)) (r3 ?x ?y) (r3 ?y ?x) (not (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r0 ?x ?z)))) (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r0 ?z ?x))) (not (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r0 ?z ?y)))))
  :effect (and (r0 ?x ?y) (not (r1 ?x ?y)) (not (r3 ?x ?y))))
 ; pick-place-gm1-rm1-leaf1-ctx4: execute with g=-1 r=-1; stands for offsets (g=-1,r=-1) (g=1,r=1)
 ;   support=296 p=0.8609 lifted effects=0
 ;   other outcomes: 0.067:{(r0 ?x ?y) (not (r3 ?x ?y))}, 0.028:{-}, 0.025:{-} ...
 (:action pick-place-gm1-rm1-leaf1-ctx4
  :parameters ( ?x - block ?y - block)
  :precondition (and (not (= ?x ?y)) (b0 ?x) (not (r1 ?x ?x)) (r3 ?x ?y) (r3 ?y ?x) (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r0 ?x ?z))) (not (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r0 ?z ?y)))))
  :effect (and (r0 ?x ?y) (not (r1 ?x ?y)) (not (r3 ?x ?y))))
 ; pick-place-gm1-rm1-leaf2: execute with g=-1 r=-1; stands for offsets (g=-1,r=-1) (g=1,r=1)
 ;   support=200 p=0.7750 lifted effects=0
 ;   other outcomes: 0.105:{(r0 ?x ?y) (not (r1 ?x ?y)) (not (r3 ?x ?y))}, 0.055:{(not (r3 ?x ?y))}, 0.025:{-} ...
 (:action pick-place-gm1-rm1-leaf2
  :parameters ( ?x - block ?y - block)
  :precondition (and (not (= ?x ?y)) (b0 ?x) (not (r1 ?x ?x)) (r3 ?x ?y) (r3 ?y ?x) (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r0 ?z ?y))))
  :effect (and (r0 ?x ?y) (not (r3 ?x ?y))))
 ; put-down-g0-leaf1-ctx1: execute with g=0 r=2; stands for offsets (g=0,r=2)
 ;   support=178 p=0.9891 lifted effects=3
 ;   other outcomes: 0.008:{(r1 ?x ?x)}, 0.001:{(not (r1 ?x ?x))}, 0.001:{-}
 (:action put-down-g0-leaf1-ctx1
  :parameters ( ?x - block)
  :precondition (and (b0 ?x) (exists (?z - block)
 (and (not (= ?z ?x)) (r0 ?x ?z))) (not (exists (?z - block)
 (and (not (= ?z ?x)) (r0 ?z ?x)))) (not (exists (?z - block)
 (and (not (= ?z ?x)) (r1 ?x ?z)))))
  :effect (and(forall (?z - block) (when (and (not (= ?z ?x)) (not (r1 ?x ?z))) (not (r0 ?x ?z))))(forall (?z - block) (when (and (not (= ?z ?x)) (not (r1 ?x ?z))) (r1 ?x ?z)))(forall (?z - block) (when (and (not (= ?z ?x)) (not (r1 ?x ?z))) (r3 ?x ?z)))(forall (?z - block) (when (and (not (= ?z ?x)) (r0 ?x ?z) (r1 ?x ?z) (not (r3 ?x ?z)) (r3 ?z ?x)) (not (r0 ?x ?z))))(forall (?z - block) (when (and (not (= ?z ?x)) (r0 ?x ?z) (r1 ?x ?z) (not (r3 ?x ?z)) (r3 ?z ?x)) (r3 ?x ?z)))(forall (?z - block ?w - block) (when (and (not (= ?z ?x)) (not (= ?w ?x)) (not (= ?w ?z)) (r0 ?z ?w) (r1 ?z ?w) (r3 ?x ?z) (not (r3 ?z ?w)) (not (r3 ?z ?x))) (not (r0 ?z ?w))))(forall (?z - block ?w - block) (when (and (not (= ?z ?x)) (not (= ?w ?x)) (not (= ?w ?z)) (r0 ?z ?w) (r1 ?z ?w) (r3 ?x ?z) (not (r3 ?z ?w)) (not (r3 ?z ?x))) (r3 ?z ?w)))))
 ; put-down-g0-leaf1-ctx2: execute with g=0 r=2; stands for offsets (g=0,r=2)
 ;   support=417 p=0.9891 lifted effects=3
 ;   other outcomes: 0.008:{(r1 ?x ?x)}, 0.001:{(not (r1 ?x ?x))}, 0.001:{-}
 (:action put-down-g0-leaf1-ctx2
  :parameters ( ?x - block)
  :precondition (and (b0 ?x) (exists (?z - block)
 (and (not (= ?z ?x)) (r0 ?x ?z))) (not (exists (?z - block)
 (and (not (= ?z ?x)) (r0 ?z ?x)))) (exists (?z - block)
 (and (not (= ?z ?x)) (r1 ?x ?z))))
  :effect (and(forall (?z - block) (when (and (not (= ?z ?x)) (not (r1 ?x ?z))) (not (r0 ?x ?z))))(forall (?z - block) (when (and (not (= ?z ?x)) (not (r1 ?x ?z))) (r1 ?x ?z)))(forall (?z - block) (when (and (not (= ?z ?x)) (not (r1 ?x ?z))) (r3 ?x ?z)))(forall (?z - block) (when (and (not (= ?z ?x)) (r0 ?x ?z) (r1 ?x ?z) (not (r3 ?x ?z)) (r3 ?z ?x)) (not (r0 ?x ?z))))(forall (?z - block) (when (and (not (= ?z ?x)) (r0 ?x ?z) (r1 ?x ?z) (not (r3 ?x ?z)) (r3 ?z ?x)) (r3 ?x ?z)))(forall (?z - block ?w - block) (when (and (not (= ?z ?x)) (not (= ?w ?x)) (not (= ?w ?z)) (r0 ?z ?w) (r1 ?z ?w) (r3 ?x ?z) (not (r3 ?z ?w)) (not (r3 ?z ?x))) (not (r0 ?z ?w))))(forall (?z - block ?w - block) (when (and (not (= ?z ?x)) (not (= ?w ?x)) (not (= ?w ?z)) (r0 ?z ?w) (r1 ?z ?w) (r3 ?x ?z) (not (r3 ?z ?w)) (not (r3 ?z ?x))) (r3 ?z ?w)))))
 ; put-down-g0-leaf1-ctx3: execute with g=0 r=2; stands for offsets (g=0,r=2)
 ;   support=142 p=0.9891 lifted effects=3
 ;   other outcomes: 0.008:{(r1 ?x ?x)}, 0.001:{(not (r1 ?x ?x))}, 0.001:{-}
 (:action put-down-g0-leaf1-ctx3
  :parameters ( ?x - block)
  :precondition (and (b0 ?x) (exists (?z - block)
 (and (not (= ?z ?x)) (r0 ?x ?z))) (exists (?z - block)
 (and (not (= ?z ?x)) (r0 ?z ?x))))
  :effect (and(forall (?z - block) (when (and (not (= ?z ?x)) (not (r1 ?x ?z))) (not (r0 ?x ?z))))(forall (?z - block) (when (and (not (= ?z ?x)) (not (r1 ?x ?z))) (r1 ?x ?z)))(forall (?z - block) (when (and (not (= ?z ?x)) (not (r1 ?x ?z))) (r3 ?x ?z)))(forall (?z - block) (when (and (not (= ?z ?x)) (r0 ?x ?z) (r1 ?x ?z) (not (r3 ?x ?z)) (r3 ?z ?x)) (not (r0 ?x ?z))))(forall (?z - block) (when (and (not (= ?z ?x)) (r0 ?x ?z) (r1 ?x ?z) (not (r3 ?x ?z)) (r3 ?z ?x)) (r3 ?x ?z)))(forall (?z - block ?w - block) (when (and (not (= ?z ?x)) (not (= ?w ?x)) (not (= ?w ?z)) (r0 ?z ?w) (r1 ?z ?w) (r3 ?x ?z) (not (r3 ?z ?w)) (not (r3 ?z ?x))) (not (r0 ?z ?w))))(forall (?z - block ?w - block) (when (and (not (= ?z ?x)) (not (= ?w ?x)) (not (= ?w ?z)) (r0 ?z ?w) (r1 ?z ?w) (r3 ?x ?z) (not (r3 ?z ?w)) (not (r3 ?z ?x))) (r3 ?z ?w)))))
 ; put-down-g0-leaf2-ctx1: execute with g=0 r=2; stands for offsets (g=0,r=2)
 ;   support=514 p=0.9775 lifted effects=3
 ;   other outcomes: 0.018:{-}, 0.005:{-}
 (:action put-down-g0-leaf2-ctx1
  :parameters ( ?x - block)
  :precondition (and (not (b0 ?x)) (exists (?z - block)
 (and (not (= ?z ?x)) (r0 ?x ?z))) (not (exists (?z - block)
 (and (not (= ?z ?x)) (r0 ?z ?x)))))
  :effect (and (r1 ?x ?x)(forall (?z - block) (when (and (not (= ?z ?x)) (not (r1 ?x ?z))) (not (r0 ?x ?z))))(forall (?z - block) (when (and (not (= ?z ?x)) (not (r1 ?x ?z))) (r1 ?x ?z)))(forall (?z - block) (when (and (not (= ?z ?x)) (not (r1 ?x ?z))) (r3 ?x ?z)))(forall (?z - block) (when (and (not (= ?z ?x)) (r0 ?x ?z) (r1 ?x ?z) (not (r3 ?x ?z)) (r3 ?z ?x)) (not (r0 ?x ?z))))(forall (?z - block) (when (and (not (= ?z ?x)) (r0 ?x ?z) (r1 ?x ?z) (not (r3 ?x ?z)) (r3 ?z ?x)) (r3 ?x ?z)))(forall (?z - block ?w - block) (when (and (not (= ?z ?x)) (not (= ?w ?x)) (not (= ?w ?z)) (r0 ?z ?w) (r1 ?z ?w) (r3 ?x ?z) (not (r3 ?z ?w)) (not (r3 ?z ?x))) (not (r0 ?z ?w))))(forall (?z - block ?w - block) (when (and (not (= ?z ?x)) (not (= ?w ?x)) (not (= ?w ?z)) (r0 ?z ?w) (r1 ?z ?w) (r3 ?x ?z) (not (r3 ?z ?w)) (not (r3 ?z ?x))) (r3 ?z ?w)))))
 ; put-down-g0-leaf2-ctx2: execute with g=0 r=2; stands for offsets (g=0,r=2)
 ;   support=107 p=0.9775 lifted effects=3
 ;   other outcomes: 0.018:{-}, 0.005:{-}
 (:action put-down-g0-leaf2-ctx2
  :parameters ( ?x - block)
  :precondition (and (not (b0 ?x)) (exists (?z - block)
 (and (not (= ?z ?x)) (r0 ?x ?z))) (exists (?z - block)
 (and (not (= ?z ?x)) (r0 ?z ?x))))
  :effect (and (r1 ?x ?x)(forall (?z - block) (when (and (not (= ?z ?x)) (not (r1 ?x ?z))) (not (r0 ?x ?z))))(forall (?z - block) (when (and (not (= ?z ?x)) (not (r1 ?x ?z))) (r1 ?x ?z)))(forall (?z - block) (when (and (not (= ?z ?x)) (not (r1 ?x ?z))) (r3 ?x ?z)))(forall (?z - block) (when (and (not (= ?z ?x)) (r0 ?x ?z) (r1 ?x ?z) (not (r3 ?x ?z)) (r3 ?z ?x)) (not (r0 ?x ?z))))(forall (?z - block) (when (and (not (= ?z ?x)) (r0 ?x ?z) (r1 ?x ?z) (not (r3 ?x ?z)) (r3 ?z ?x)) (r3 ?x ?z)))(forall (?z - block ?w - block) (when (and (not (= ?z ?x)) (not (= ?w ?x)) (not (= ?w ?z)) (r0 ?z ?w) (r1 ?z ?w) (r3 ?x ?z) (not (r3 ?z ?w)) (not (r3 ?z ?x))) (not (r0 ?z ?w))))(forall (?z - block ?w - block) (when (and (not (= ?z ?x)) (not (= ?w ?x)) (not (= ?w ?z)) (r0 ?z ?w) (r1 ?z ?w) (r3 ?x ?z) (not (r3 ?z ?w)) (not (r3 ?z ?x))) (r3 ?z ?w)))))
 ; pick-place-gm1-r1-leaf1-ctx1: execute with g=-1 r=1; stands for offsets (g=-1,r=1)
 ;   support=393 p=0.6457 lifted effects=0
 ;   other outcomes: 0.126:{-}, 0.088:{-}, 0.036:{(r0 ?x ?y) (not (r1 ?x ?y)) (not (r3 ?x ?y))} ...
 (:action pick-place-gm1-r1-leaf1-ctx1
  :parameters ( ?x - block ?y - block)
  :precondition (and (not (= ?x ?y)) (b0 ?x) (b0 ?y) (not (r0 ?x ?y)) (not (r0 ?y ?x)) (not (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r0 ?x ?z)))) (not (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r0 ?y ?z)))) (not (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r0 ?z ?x)))))
  :effect (and (not (r3 ?x ?y))))
 ; pick-place-gm1-r1-leaf1-ctx2: execute with g=-1 r=1; stands for offsets (g=-1,r=1)
 ;   support=51 p=0.6457 lifted effects=0
 ;   other outcomes: 0.126:{-}, 0.088:{-}, 0.036:{(r0 ?x ?y) (not (r1 ?x ?y)) (not (r3 ?x ?y))} ...
 (:action pick-place-gm1-r1-leaf1-ctx2
  :parameters ( ?x - block ?y - block)
  :precondition (and (not (= ?x ?y)) (b0 ?x) (b0 ?y) (not (r0 ?x ?y)) (not (r0 ?y ?x)) (not (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r0 ?x ?z)))) (not (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r0 ?y ?z)))) (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r0 ?z ?x))))
  :effect (and (not (r3 ?x ?y))))
 ; pick-place-gm1-r1-leaf1-ctx3: execute with g=-1 r=1; stands for offsets (g=-1,r=1)
 ;   support=72 p=0.6457 lifted effects=0
 ;   other outcomes: 0.126:{-}, 0.088:{-}, 0.036:{(r0 ?x ?y) (not (r1 ?x ?y)) (not (r3 ?x ?y))} ...
 (:action pick-place-gm1-r1-leaf1-ctx3
  :parameters ( ?x - block ?y - block)
  :precondition (and (not (= ?x ?y)) (b0 ?x) (b0 ?y) (not (r0 ?x ?y)) (not (r0 ?y ?x)) (not (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r0 ?x ?z)))) (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r0 ?y ?z))))
  :effect (and (not (r3 ?x ?y))))
 ; pick-place-gm1-r1-leaf1-ctx4: execute with g=-1 r=1; stands for offsets (g=-1,r=1)
 ;   support=88 p=0.6457 lifted effects=0
 ;   other outcomes: 0.126:{-}, 0.088:{-}, 0.036:{(r0 ?x ?y) (not (r1 ?x ?y)) (not (r3 ?x ?y))} ...
 (:action pick-place-gm1-r1-leaf1-ctx4
  :parameters ( ?x - block ?y - block)
  :precondition (and (not (= ?x ?y)) (b0 ?x) (b0 ?y) (not (r0 ?x ?y)) (not (r0 ?y ?x)) (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r0 ?x ?z))))
  :effect (and (not (r3 ?x ?y))))
 ; pick-place-gm1-r1-leaf2-ctx1: execute with g=-1 r=1; stands for offsets (g=-1,r=1)
 ;   support=112 p=0.6844 lifted effects=0
 ;   other outcomes: 0.133:{(not (r0 ?x ?y))}, 0.057:{-}, 0.049:{(not (r0 ?x ?y)) (r1 ?x ?y) (r3 ?x ?y)} ...
 (:action pick-place-gm1-r1-leaf2-ctx1
  :parameters ( ?x - block ?y - block)
  :precondition (and (not (= ?x ?y)) (b0 ?x) (b0 ?y) (r0 ?x ?y) (not (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r2 ?z ?x)))))
  :effect (and (not (r0 ?x ?y)) (r1 ?x ?y)))
 ; pick-place-gm1-r1-leaf2-ctx2: execute with g=-1 r=1; stands for offsets (g=-1,r=1)
 ;   support=78 p=0.6844 lifted effects=0
 ;   other outcomes: 0.133:{(not (r0 ?x ?y))}, 0.057:{-}, 0.049:{(not (r0 ?x ?y)) (r1 ?x ?y) (r3 ?x ?y)} ...
 (:action pick-place-gm1-r1-leaf2-ctx2
  :parameters ( ?x - block ?y - block)
  :precondition (and (not (= ?x ?y)) (b0 ?x) (b0 ?y) (r0 ?x ?y) (not (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r0 ?z ?y)))) (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r2 ?z ?x))))
  :effect (and (not (r0 ?x ?y)) (r1 ?x ?y)))
 ; pick-place-gm1-r1-leaf2-ctx3: execute with g=-1 r=1; stands for offsets (g=-1,r=1)
 ;   support=73 p=0.6844 lifted effects=0
 ;   other outcomes: 0.133:{(not (r0 ?x ?y))}, 0.057:{-}, 0.049:{(not (r0 ?x ?y)) (r1 ?x ?y) (r3 ?x ?y)} ...
 (:action pick-place-gm1-r1-leaf2-ctx3
  :parameters ( ?x - block ?y - block)
  :precondition (and (not (= ?x ?y)) (b0 ?x) (b0 ?y) (r0 ?x ?y) (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r0 ?z ?y))) (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r2 ?z ?x))))
  :effect (and (not (r0 ?x ?y)) (r1 ?x ?y)))
 ; pick-place-gm1-r1-leaf3-ctx1: execute with g=-1 r=1; stands for offsets (g=-1,r=1)
 ;   support=83 p=0.5780 lifted effects=0
 ;   other outcomes: 0.376:{(not (r0 ?x ?y)) (r1 ?x ?y) (r3 ?x ?y)}, 0.028:{(not (r0 ?x ?y))}, 0.009:{-} ...
 (:action pick-place-gm1-r1-leaf3-ctx1
  :parameters ( ?x - block ?y - block)
  :precondition (and (not (= ?x ?y)) (b0 ?x) (not (b0 ?y)) (r0 ?x ?y) (not (r1 ?x ?y)))
  :effect (and (not (r0 ?x ?y)) (r3 ?x ?y)))
 ; pick-place-gm1-r1-leaf3-ctx2: execute with g=-1 r=1; stands for offsets (g=-1,r=1)
 ;   support=68 p=0.5780 lifted effects=0
 ;   other outcomes: 0.376:{(not (r0 ?x ?y)) (r1 ?x ?y) (r3 ?x ?y)}, 0.028:{(not (r0 ?x ?y))}, 0.009:{-} ...
 (:action pick-place-gm1-r1-leaf3-ctx2
  :parameters ( ?x - block ?y - block)
  :precondition (and (not (= ?x ?y)) (b0 ?x) (not (b0 ?y)) (r0 ?x ?y) (r1 ?x ?y) (not (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r2 ?z ?x)))))
  :effect (and (not (r0 ?x ?y)) (r3 ?x ?y)))
 ; pick-place-gm1-r1-leaf3-ctx3: execute with g=-1 r=1; stands for offsets (g=-1,r=1)
 ;   support=67 p=0.5780 lifted effects=0
 ;   other outcomes: 0.376:{(not (r0 ?x ?y)) (r1 ?x ?y) (r3 ?x ?y)}, 0.028:{(not (r0 ?x ?y))}, 0.009:{-} ...
 (:action pick-place-gm1-r1-leaf3-ctx3
  :parameters ( ?x - block ?y - block)
  :precondition (and (not (= ?x ?y)) (b0 ?x) (not (b0 ?y)) (r0 ?x ?y) (r1 ?x ?y) (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r2 ?z ?x))))
  :effect (and (not (r0 ?x ?y)) (r3 ?x ?y)))
 ; pick-place-g1-rm1-leaf1-ctx1: execute with g=1 r=-1; stands for offsets (g=1,r=-1)
 ;   support=86 p=0.7366 lifted effects=0
 ;   other outcomes: 0.066:{-}, 0.060:{-}, 0.051:{(r0 ?x ?y) (not (r1 ?x ?y)) (not (r3 ?x ?y))} ...
 (:action pick-place-g1-rm1-leaf1-ctx1
  :parameters ( ?x - block ?y - block)
  :precondition (and (not (= ?x ?y)) (b0 ?x) (b0 ?y) (not (r0 ?x ?y)) (r1 ?x ?y) (r3 ?y ?x) (not (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r2 ?z ?x)))))
  :effect (and (r0 ?x ?y) (not (r3 ?x ?y))))
 ; pick-place-g1-rm1-leaf1-ctx2: execute with g=1 r=-1; stands for offsets (g=1,r=-1)
 ;   support=256 p=0.7366 lifted effects=0
 ;   other outcomes: 0.066:{-}, 0.060:{-}, 0.051:{(r0 ?x ?y) (not (r1 ?x ?y)) (not (r3 ?x ?y))} ...
 (:action pick-place-g1-rm1-leaf1-ctx2
  :parameters ( ?x - block ?y - block)
  :precondition (and (not (= ?x ?y)) (b0 ?x) (b0 ?y) (not (r0 ?x ?y)) (r1 ?x ?y) (r3 ?y ?x) (not (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r0 ?x ?z)))) (not (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r0 ?z ?x)))) (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r2 ?z ?x))))
  :effect (and (r0 ?x ?y) (not (r3 ?x ?y))))
 ; pick-place-g1-rm1-leaf1-ctx3: execute with g=1 r=-1; stands for offsets (g=1,r=-1)
 ;   support=55 p=0.7366 lifted effects=0
 ;   other outcomes: 0.066:{-}, 0.060:{-}, 0.051:{(r0 ?x ?y) (not (r1 ?x ?y)) (not (r3 ?x ?y))} ...
 (:action pick-place-g1-rm1-leaf1-ctx3
  :parameters ( ?x - block ?y - block)
  :precondition (and (not (= ?x ?y)) (b0 ?x) (b0 ?y) (not (r0 ?x ?y)) (r1 ?x ?y) (r3 ?y ?x) (not (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r0 ?x ?z)))) (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r0 ?z ?x))) (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r2 ?z ?x))))
  :effect (and (r0 ?x ?y) (not (r3 ?x ?y))))
 ; pick-place-g1-rm1-leaf1-ctx4: execute with g=1 r=-1; stands for offsets (g=1,r=-1)
 ;   support=70 p=0.7366 lifted effects=0
 ;   other outcomes: 0.066:{-}, 0.060:{-}, 0.051:{(r0 ?x ?y) (not (r1 ?x ?y)) (not (r3 ?x ?y))} ...
 (:action pick-place-g1-rm1-leaf1-ctx4
  :parameters ( ?x - block ?y - block)
  :precondition (and (not (= ?x ?y)) (b0 ?x) (b0 ?y) (not (r0 ?x ?y)) (r1 ?x ?y) (r3 ?y ?x) (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r0 ?x ?z))) (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r2 ?z ?x))))
  :effect (and (r0 ?x ?y) (not (r3 ?x ?y))))
 ; pick-place-g1-rm1-leaf2-ctx1: execute with g=1 r=-1; stands for offsets (g=1,r=-1)
 ;   support=83 p=0.6645 lifted effects=0
 ;   other outcomes: 0.290:{(not (r0 ?x ?y)) (r1 ?x ?y) (r3 ?x ?y)}, 0.023:{-}, 0.010:{-} ...
 (:action pick-place-g1-rm1-leaf2-ctx1
  :parameters ( ?x - block ?y - block)
  :precondition (and (not (= ?x ?y)) (b0 ?x) (not (b0 ?y)) (not (r1 ?x ?y)))
  :effect (and (r1 ?x ?y)))
 ; pick-place-g1-rm1-leaf2-ctx2: execute with g=1 r=-1; stands for offsets (g=1,r=-1)
 ;   support=126 p=0.6645 lifted effects=0
 ;   other outcomes: 0.290:{(not (r0 ?x ?y)) (r1 ?x ?y) (r3 ?x ?y)}, 0.023:{-}, 0.010:{-} ...
 (:action pick-place-g1-rm1-leaf2-ctx2
  :parameters ( ?x - block ?y - block)
  :precondition (and (not (= ?x ?y)) (b0 ?x) (b0 ?y) (not (r1 ?x ?y)) (not (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r2 ?z ?x)))))
  :effect (and (r1 ?x ?y)))
 ; pick-place-g1-rm1-leaf2-ctx3: execute with g=1 r=-1; stands for offsets (g=1,r=-1)
 ;   support=98 p=0.6645 lifted effects=0
 ;   other outcomes: 0.290:{(not (r0 ?x ?y)) (r1 ?x ?y) (r3 ?x ?y)}, 0.023:{-}, 0.010:{-} ...
 (:action pick-place-g1-rm1-leaf2-ctx3
  :parameters ( ?x - block ?y - block)
  :precondition (and (not (= ?x ?y)) (b0 ?x) (b0 ?y) (not (r1 ?x ?y)) (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r2 ?z ?x))))
  :effect (and (r1 ?x ?y)))
 ; pick-place-g1-rm1-leaf3-ctx1: execute with g=1 r=-1; stands for offsets (g=1,r=-1)
 ;   support=91 p=0.6585 lifted effects=0
 ;   other outcomes: 0.141:{-}, 0.127:{-}, 0.015:{(not (r3 ?x ?y))} ...
 (:action pick-place-g1-rm1-leaf3-ctx1
  :parameters ( ?x - block ?y - block)
  :precondition (and (not (= ?x ?y)) (b0 ?x) (r0 ?x ?y) (r1 ?x ?y) (not (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r0 ?z ?y)))) (not (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r1 ?z ?x)))))
  :effect (and (not (r0 ?x ?y)) (r3 ?x ?y)))
 ; pick-place-g1-rm1-leaf3-ctx2: execute with g=1 r=-1; stands for offsets (g=1,r=-1)
 ;   support=52 p=0.6585 lifted effects=0
 ;   other outcomes: 0.141:{-}, 0.127:{-}, 0.015:{(not (r3 ?x ?y))} ...
 (:action pick-place-g1-rm1-leaf3-ctx2
  :parameters ( ?x - block ?y - block)
  :precondition (and (not (= ?x ?y)) (b0 ?x) (r0 ?x ?y) (r1 ?x ?y) (not (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r0 ?z ?y)))) (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r1 ?z ?x))))
  :effect (and (not (r0 ?x ?y)) (r3 ?x ?y)))
 ; pick-place-g1-rm1-leaf3-ctx3: execute with g=1 r=-1; stands for offsets (g=1,r=-1)
 ;   support=62 p=0.6585 lifted effects=0
 ;   other outcomes: 0.141:{-}, 0.127:{-}, 0.015:{(not (r3 ?x ?y))} ...
 (:action pick-place-g1-rm1-leaf3-ctx3
  :parameters ( ?x - block ?y - block)
  :precondition (and (not (= ?x ?y)) (b0 ?x) (r0 ?x ?y) (r1 ?x ?y) (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r0 ?z ?y))))
  :effect (and (not (r0 ?x ?y)) (r3 ?x ?y)))
 ; pick-place-g1-r0-leaf1-ctx1: execute with g=1 r=0; stands for offsets (g=1,r=0)
 ;   support=145 p=0.7549 lifted effects=0
 ;   other outcomes: 0.109:{-}, 0.045:{-}, 0.041:{(r0 ?x ?y) (not (r1 ?x ?y)) (not (r3 ?x ?y))} ...
 (:action pick-place-g1-r0-leaf1-ctx1
  :parameters ( ?x - block ?y - block)
  :precondition (and (not (= ?x ?y)) (b0 ?x) (not (r0 ?x ?y)) (r1 ?y ?y) (not (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r2 ?z ?x)))))
  :effect (and (r0 ?x ?y) (not (r3 ?x ?y))))
 ; pick-place-g1-r0-leaf1-ctx2: execute with g=1 r=0; stands for offsets (g=1,r=0)
 ;   support=353 p=0.7549 lifted effects=0
 ;   other outcomes: 0.109:{-}, 0.045:{-}, 0.041:{(r0 ?x ?y) (not (r1 ?x ?y)) (not (r3 ?x ?y))} ...
 (:action pick-place-g1-r0-leaf1-ctx2
  :parameters ( ?x - block ?y - block)
  :precondition (and (not (= ?x ?y)) (b0 ?x) (not (r0 ?x ?y)) (not (r1 ?x ?x)) (r1 ?y ?y) (not (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r0 ?x ?z)))) (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r2 ?z ?x))))
  :effect (and (r0 ?x ?y) (not (r3 ?x ?y))))
 ; pick-place-g1-r0-leaf1-ctx3: execute with g=1 r=0; stands for offsets (g=1,r=0)
 ;   support=67 p=0.7549 lifted effects=0
 ;   other outcomes: 0.109:{-}, 0.045:{-}, 0.041:{(r0 ?x ?y) (not (r1 ?x ?y)) (not (r3 ?x ?y))} ...
 (:action pick-place-g1-r0-leaf1-ctx3
  :parameters ( ?x - block ?y - block)
  :precondition (and (not (= ?x ?y)) (b0 ?x) (not (r0 ?x ?y)) (r1 ?x ?x) (r1 ?y ?y) (not (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r0 ?x ?z)))) (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r2 ?z ?x))))
  :effect (and (r0 ?x ?y) (not (r3 ?x ?y))))
 ; pick-place-g1-r0-leaf1-ctx4: execute with g=1 r=0; stands for offsets (g=1,r=0)
 ;   support=96 p=0.7549 lifted effects=0
 ;   other outcomes: 0.109:{-}, 0.045:{-}, 0.041:{(r0 ?x ?y) (not (r1 ?x ?y)) (not (r3 ?x ?y))} ...
 (:action pick-place-g1-r0-leaf1-ctx4
  :parameters ( ?x - block ?y - block)
  :precondition (and (not (= ?x ?y)) (b0 ?x) (not (r0 ?x ?y)) (r1 ?y ?y) (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r0 ?x ?z))) (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r2 ?z ?x))))
  :effect (and (r0 ?x ?y) (not (r3 ?x ?y))))
 ; pick-place-g1-r0-leaf2-ctx1: execute with g=1 r=0; stands for offsets (g=1,r=0)
 ;   support=93 p=0.6617 lifted effects=0
 ;   other outcomes: 0.145:{(r0 ?x ?y) (not (r3 ?x ?y))}, 0.064:{-}, 0.053:{-} ...
 (:action pick-place-g1-r0-leaf2-ctx1
  :parameters ( ?x - block ?y - block)
  :precondition (and (not (= ?x ?y)) (b0 ?x) (not (r0 ?x ?y)) (not (r1 ?y ?y)) (r3 ?y ?x) (not (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r2 ?z ?x)))))
  :effect (and (r0 ?x ?y) (not (r1 ?x ?y)) (not (r3 ?x ?y))))
 ; pick-place-g1-r0-leaf2-ctx2: execute with g=1 r=0; stands for offsets (g=1,r=0)
 ;   support=256 p=0.6617 lifted effects=0
 ;   other outcomes: 0.145:{(r0 ?x ?y) (not (r3 ?x ?y))}, 0.064:{-}, 0.053:{-} ...
 (:action pick-place-g1-r0-leaf2-ctx2
  :parameters ( ?x - block ?y - block)
  :precondition (and (not (= ?x ?y)) (b0 ?x) (not (r0 ?x ?y)) (not (r1 ?y ?y)) (r3 ?y ?x) (not (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r0 ?x ?z)))) (not (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r0 ?y ?z)))) (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r2 ?z ?x))))
  :effect (and (r0 ?x ?y) (not (r1 ?x ?y)) (not (r3 ?x ?y))))
 ; pick-place-g1-r0-leaf2-ctx3: execute with g=1 r=0; stands for offsets (g=1,r=0)
 ;   support=59 p=0.6617 lifted effects=0
 ;   other outcomes: 0.145:{(r0 ?x ?y) (not (r3 ?x ?y))}, 0.064:{-}, 0.053:{-} ...
 (:action pick-place-g1-r0-leaf2-ctx3
  :parameters ( ?x - block ?y - block)
  :precondition (and (not (= ?x ?y)) (b0 ?x) (not (r0 ?x ?y)) (not (r1 ?y ?y)) (r3 ?y ?x) (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r0 ?x ?z))) (not (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r0 ?y ?z)))) (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r2 ?z ?x))))
  :effect (and (r0 ?x ?y) (not (r1 ?x ?y)) (not (r3 ?x ?y))))
 ; pick-place-g1-r0-leaf2-ctx4: execute with g=1 r=0; stands for offsets (g=1,r=0)
 ;   support=124 p=0.6617 lifted effects=0
 ;   other outcomes: 0.145:{(r0 ?x ?y) (not (r3 ?x ?y))}, 0.064:{-}, 0.053:{-} ...
 (:action pick-place-g1-r0-leaf2-ctx4
  :parameters ( ?x - block ?y - block)
  :precondition (and (not (= ?x ?y)) (b0 ?x) (not (r0 ?x ?y)) (not (r1 ?y ?y)) (r3 ?y ?x) (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r0 ?y ?z))) (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r2 ?z ?x))))
  :effect (and (r0 ?x ?y) (not (r1 ?x ?y)) (not (r3 ?x ?y))))
)
