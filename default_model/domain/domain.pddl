; Domain learned by symbolic.operators from binarised Relational DeepSym symbols.
; 4 object-symbol bits, 4 relation heads, 62 operators.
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
 ; put-down-g1-leaf1-ctx1: execute with g=1 r=2; stands for offsets (g=1,r=2) (g=-1,r=2)
 ;   support=339 p=0.9763 lifted effects=2
 ;   other outcomes: 0.016:{-}, 0.007:{(r1 ?x ?x)}, 0.001:{(not (r1 ?x ?x))}
 (:action put-down-g1-leaf1-ctx1
  :parameters ( ?x - block)
  :precondition (and (b0 ?x) (exists (?z - block)
 (and (not (= ?z ?x)) (r0 ?x ?z))) (not (exists (?z - block)
 (and (not (= ?z ?x)) (r0 ?z ?x)))) (not (exists (?z - block)
 (and (not (= ?z ?x)) (r1 ?x ?z)))))
  :effect (and(forall (?z - block) (when (and (not (= ?z ?x)) (not (r1 ?x ?z)) (not (r3 ?x ?z))) (not (r0 ?x ?z))))(forall (?z - block) (when (and (not (= ?z ?x)) (not (r1 ?x ?z)) (not (r3 ?x ?z))) (r1 ?x ?z)))(forall (?z - block) (when (and (not (= ?z ?x)) (not (r1 ?x ?z)) (not (r3 ?x ?z))) (r3 ?x ?z)))(forall (?z - block) (when (and (not (= ?z ?x)) (r0 ?x ?z) (r1 ?x ?z) (not (r3 ?x ?z)) (r3 ?z ?x)) (not (r0 ?x ?z))))(forall (?z - block) (when (and (not (= ?z ?x)) (r0 ?x ?z) (r1 ?x ?z) (not (r3 ?x ?z)) (r3 ?z ?x)) (r3 ?x ?z)))))
 ; put-down-g1-leaf1-ctx2: execute with g=1 r=2; stands for offsets (g=1,r=2) (g=-1,r=2)
 ;   support=931 p=0.9763 lifted effects=2
 ;   other outcomes: 0.016:{-}, 0.007:{(r1 ?x ?x)}, 0.001:{(not (r1 ?x ?x))}
 (:action put-down-g1-leaf1-ctx2
  :parameters ( ?x - block)
  :precondition (and (b0 ?x) (exists (?z - block)
 (and (not (= ?z ?x)) (r0 ?x ?z))) (not (exists (?z - block)
 (and (not (= ?z ?x)) (r0 ?z ?x)))) (exists (?z - block)
 (and (not (= ?z ?x)) (r1 ?x ?z))))
  :effect (and(forall (?z - block) (when (and (not (= ?z ?x)) (not (r1 ?x ?z)) (not (r3 ?x ?z))) (not (r0 ?x ?z))))(forall (?z - block) (when (and (not (= ?z ?x)) (not (r1 ?x ?z)) (not (r3 ?x ?z))) (r1 ?x ?z)))(forall (?z - block) (when (and (not (= ?z ?x)) (not (r1 ?x ?z)) (not (r3 ?x ?z))) (r3 ?x ?z)))(forall (?z - block) (when (and (not (= ?z ?x)) (r0 ?x ?z) (r1 ?x ?z) (not (r3 ?x ?z)) (r3 ?z ?x)) (not (r0 ?x ?z))))(forall (?z - block) (when (and (not (= ?z ?x)) (r0 ?x ?z) (r1 ?x ?z) (not (r3 ?x ?z)) (r3 ?z ?x)) (r3 ?x ?z)))))
 ; put-down-g1-leaf1-ctx3: execute with g=1 r=2; stands for offsets (g=1,r=2) (g=-1,r=2)
 ;   support=250 p=0.9763 lifted effects=2
 ;   other outcomes: 0.016:{-}, 0.007:{(r1 ?x ?x)}, 0.001:{(not (r1 ?x ?x))}
 (:action put-down-g1-leaf1-ctx3
  :parameters ( ?x - block)
  :precondition (and (b0 ?x) (exists (?z - block)
 (and (not (= ?z ?x)) (r0 ?x ?z))) (exists (?z - block)
 (and (not (= ?z ?x)) (r0 ?z ?x))))
  :effect (and(forall (?z - block) (when (and (not (= ?z ?x)) (not (r1 ?x ?z)) (not (r3 ?x ?z))) (not (r0 ?x ?z))))(forall (?z - block) (when (and (not (= ?z ?x)) (not (r1 ?x ?z)) (not (r3 ?x ?z))) (r1 ?x ?z)))(forall (?z - block) (when (and (not (= ?z ?x)) (not (r1 ?x ?z)) (not (r3 ?x ?z))) (r3 ?x ?z)))(forall (?z - block) (when (and (not (= ?z ?x)) (r0 ?x ?z) (r1 ?x ?z) (not (r3 ?x ?z)) (r3 ?z ?x)) (not (r0 ?x ?z))))(forall (?z - block) (when (and (not (= ?z ?x)) (r0 ?x ?z) (r1 ?x ?z) (not (r3 ?x ?z)) (r3 ?z ?x)) (r3 ?x ?z)))))
 ; pick-place-g0-r0-leaf1-ctx1: execute with g=0 r=0; stands for offsets (g=0,r=0)
 ;   support=1081 p=0.7363 lifted effects=1
 ;   other outcomes: 0.101:{-}, 0.063:{(r0 ?x ?y) (not (r1 ?x ?x)) (not (r3 ?x ?y))}, 0.038:{(not (r1 ?x ?x))} ...
 (:action pick-place-g0-r0-leaf1-ctx1
  :parameters ( ?x - block ?y - block)
  :precondition (and (not (= ?x ?y)) (not (b0 ?x)) (not (r0 ?y ?x)) (r1 ?x ?x) (not (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r0 ?z ?x)))) (not (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r0 ?z ?y)))))
  :effect (and (r0 ?x ?y) (not (r1 ?x ?x)) (not (r1 ?x ?y)) (not (r3 ?x ?y))(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (r3 ?x ?z) (not (r3 ?y ?z)) (r3 ?z ?x)) (r0 ?x ?z)))(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (r3 ?x ?z) (not (r3 ?y ?z)) (r3 ?z ?x)) (not (r3 ?x ?z))))))
 ; pick-place-g0-r0-leaf1-ctx2: execute with g=0 r=0; stands for offsets (g=0,r=0)
 ;   support=86 p=0.7363 lifted effects=1
 ;   other outcomes: 0.101:{-}, 0.063:{(r0 ?x ?y) (not (r1 ?x ?x)) (not (r3 ?x ?y))}, 0.038:{(not (r1 ?x ?x))} ...
 (:action pick-place-g0-r0-leaf1-ctx2
  :parameters ( ?x - block ?y - block)
  :precondition (and (not (= ?x ?y)) (b0 ?x) (not (r0 ?y ?x)) (r1 ?x ?x) (not (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r0 ?z ?x)))) (not (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r0 ?z ?y)))))
  :effect (and (r0 ?x ?y) (not (r1 ?x ?x)) (not (r1 ?x ?y)) (not (r3 ?x ?y))(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (r3 ?x ?z) (not (r3 ?y ?z)) (r3 ?z ?x)) (r0 ?x ?z)))(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (r3 ?x ?z) (not (r3 ?y ?z)) (r3 ?z ?x)) (not (r3 ?x ?z))))))
 ; pick-place-g0-r0-leaf1-ctx3: execute with g=0 r=0; stands for offsets (g=0,r=0)
 ;   support=76 p=0.7363 lifted effects=1
 ;   other outcomes: 0.101:{-}, 0.063:{(r0 ?x ?y) (not (r1 ?x ?x)) (not (r3 ?x ?y))}, 0.038:{(not (r1 ?x ?x))} ...
 (:action pick-place-g0-r0-leaf1-ctx3
  :parameters ( ?x - block ?y - block)
  :precondition (and (not (= ?x ?y)) (not (b0 ?y)) (not (r0 ?y ?x)) (r1 ?x ?x) (not (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r0 ?z ?x)))) (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r0 ?z ?y))))
  :effect (and (r0 ?x ?y) (not (r1 ?x ?x)) (not (r1 ?x ?y)) (not (r3 ?x ?y))(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (r3 ?x ?z) (not (r3 ?y ?z)) (r3 ?z ?x)) (r0 ?x ?z)))(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (r3 ?x ?z) (not (r3 ?y ?z)) (r3 ?z ?x)) (not (r3 ?x ?z))))))
 ; pick-place-g0-r0-leaf1-ctx4: execute with g=0 r=0; stands for offsets (g=0,r=0)
 ;   support=77 p=0.7363 lifted effects=1
 ;   other outcomes: 0.101:{-}, 0.063:{(r0 ?x ?y) (not (r1 ?x ?x)) (not (r3 ?x ?y))}, 0.038:{(not (r1 ?x ?x))} ...
 (:action pick-place-g0-r0-leaf1-ctx4
  :parameters ( ?x - block ?y - block)
  :precondition (and (not (= ?x ?y)) (b0 ?y) (not (r0 ?y ?x)) (r1 ?x ?x) (not (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r0 ?z ?x)))) (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r0 ?z ?y))))
  :effect (and (r0 ?x ?y) (not (r1 ?x ?x)) (not (r1 ?x ?y)) (not (r3 ?x ?y))(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (r3 ?x ?z) (not (r3 ?y ?z)) (r3 ?z ?x)) (r0 ?x ?z)))(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (r3 ?x ?z) (not (r3 ?y ?z)) (r3 ?z ?x)) (not (r3 ?x ?z))))))
 ; pick-place-g0-r0-leaf1-ctx5: execute with g=0 r=0; stands for offsets (g=0,r=0)
 ;   support=155 p=0.7363 lifted effects=1
 ;   other outcomes: 0.101:{-}, 0.063:{(r0 ?x ?y) (not (r1 ?x ?x)) (not (r3 ?x ?y))}, 0.038:{(not (r1 ?x ?x))} ...
 (:action pick-place-g0-r0-leaf1-ctx5
  :parameters ( ?x - block ?y - block)
  :precondition (and (not (= ?x ?y)) (not (r0 ?y ?x)) (r1 ?x ?x) (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r0 ?z ?x))))
  :effect (and (r0 ?x ?y) (not (r1 ?x ?x)) (not (r1 ?x ?y)) (not (r3 ?x ?y))(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (r3 ?x ?z) (not (r3 ?y ?z)) (r3 ?z ?x)) (r0 ?x ?z)))(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (r3 ?x ?z) (not (r3 ?y ?z)) (r3 ?z ?x)) (not (r3 ?x ?z))))))
 ; pick-place-g0-r0-leaf2-ctx1: execute with g=0 r=0; stands for offsets (g=0,r=0)
 ;   support=696 p=0.7208 lifted effects=1
 ;   other outcomes: 0.148:{(r0 ?x ?y) (not (r3 ?x ?y))}, 0.038:{-}, 0.027:{-} ...
 (:action pick-place-g0-r0-leaf2-ctx1
  :parameters ( ?x - block ?y - block)
  :precondition (and (not (= ?x ?y)) (not (r0 ?x ?y)) (not (r0 ?y ?x)) (not (r1 ?x ?x)) (not (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r0 ?x ?z)))) (not (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r0 ?z ?x)))) (not (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r0 ?z ?y)))))
  :effect (and (r0 ?x ?y) (not (r1 ?x ?y)) (not (r3 ?x ?y))(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (r3 ?x ?z) (not (r3 ?y ?z)) (r3 ?z ?x)) (r0 ?x ?z)))(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (r3 ?x ?z) (not (r3 ?y ?z)) (r3 ?z ?x)) (not (r3 ?x ?z))))))
 ; pick-place-g0-r0-leaf2-ctx2: execute with g=0 r=0; stands for offsets (g=0,r=0)
 ;   support=87 p=0.7208 lifted effects=1
 ;   other outcomes: 0.148:{(r0 ?x ?y) (not (r3 ?x ?y))}, 0.038:{-}, 0.027:{-} ...
 (:action pick-place-g0-r0-leaf2-ctx2
  :parameters ( ?x - block ?y - block)
  :precondition (and (not (= ?x ?y)) (not (r0 ?x ?y)) (not (r0 ?y ?x)) (not (r1 ?x ?x)) (not (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r0 ?x ?z)))) (not (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r0 ?z ?x)))) (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r0 ?z ?y))))
  :effect (and (r0 ?x ?y) (not (r1 ?x ?y)) (not (r3 ?x ?y))(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (r3 ?x ?z) (not (r3 ?y ?z)) (r3 ?z ?x)) (r0 ?x ?z)))(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (r3 ?x ?z) (not (r3 ?y ?z)) (r3 ?z ?x)) (not (r3 ?x ?z))))))
 ; pick-place-g0-r0-leaf2-ctx3: execute with g=0 r=0; stands for offsets (g=0,r=0)
 ;   support=161 p=0.7208 lifted effects=1
 ;   other outcomes: 0.148:{(r0 ?x ?y) (not (r3 ?x ?y))}, 0.038:{-}, 0.027:{-} ...
 (:action pick-place-g0-r0-leaf2-ctx3
  :parameters ( ?x - block ?y - block)
  :precondition (and (not (= ?x ?y)) (not (r0 ?x ?y)) (not (r0 ?y ?x)) (not (r1 ?x ?x)) (not (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r0 ?x ?z)))) (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r0 ?z ?x))))
  :effect (and (r0 ?x ?y) (not (r1 ?x ?y)) (not (r3 ?x ?y))(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (r3 ?x ?z) (not (r3 ?y ?z)) (r3 ?z ?x)) (r0 ?x ?z)))(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (r3 ?x ?z) (not (r3 ?y ?z)) (r3 ?z ?x)) (not (r3 ?x ?z))))))
 ; pick-place-g0-r0-leaf2-ctx4: execute with g=0 r=0; stands for offsets (g=0,r=0)
 ;   support=281 p=0.7208 lifted effects=1
 ;   other outcomes: 0.148:{(r0 ?x ?y) (not (r3 ?x ?y))}, 0.038:{-}, 0.027:{-} ...
 (:action pick-place-g0-r0-leaf2-ctx4
  :parameters ( ?x - block ?y - block)
  :precondition (and (not (= ?x ?y)) (not (r0 ?x ?y)) (not (r0 ?y ?x)) (not (r1 ?x ?x)) (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r0 ?x ?z))))
  :effect (and (r0 ?x ?y) (not (r1 ?x ?y)) (not (r3 ?x ?y))(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (r3 ?x ?z) (not (r3 ?y ?z)) (r3 ?z ?x)) (r0 ?x ?z)))(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (r3 ?x ?z) (not (r3 ?y ?z)) (r3 ?z ?x)) (not (r3 ?x ?z))))))
 ; pick-place-g0-rm1-leaf1-ctx1: execute with g=0 r=-1; stands for offsets (g=0,r=-1) (g=-1,r=0) (g=0,r=1)
 ;   support=1045 p=0.8445 lifted effects=1
 ;   other outcomes: 0.048:{-}, 0.047:{(r0 ?x ?y) (not (r1 ?x ?y)) (not (r3 ?x ?y))}, 0.035:{-} ...
 (:action pick-place-g0-rm1-leaf1-ctx1
  :parameters ( ?x - block ?y - block)
  :precondition (and (not (= ?x ?y)) (b0 ?x) (not (r0 ?x ?y)) (not (r1 ?x ?x)) (r1 ?y ?y) (not (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r0 ?x ?z)))) (not (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r0 ?z ?x)))) (not (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r0 ?z ?y)))))
  :effect (and (r0 ?x ?y) (not (r3 ?x ?y))(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (not (r0 ?y ?z)) (not (r1 ?x ?z)) (r1 ?z ?y) (not (r3 ?x ?z))) (not (r0 ?x ?z))))(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (not (r0 ?y ?z)) (not (r1 ?x ?z)) (r1 ?z ?y) (not (r3 ?x ?z))) (r1 ?x ?z)))(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (not (r0 ?y ?z)) (not (r1 ?x ?z)) (r1 ?z ?y) (not (r3 ?x ?z))) (r3 ?x ?z)))))
 ; pick-place-g0-rm1-leaf1-ctx2: execute with g=0 r=-1; stands for offsets (g=0,r=-1) (g=-1,r=0) (g=0,r=1)
 ;   support=238 p=0.8445 lifted effects=1
 ;   other outcomes: 0.048:{-}, 0.047:{(r0 ?x ?y) (not (r1 ?x ?y)) (not (r3 ?x ?y))}, 0.035:{-} ...
 (:action pick-place-g0-rm1-leaf1-ctx2
  :parameters ( ?x - block ?y - block)
  :precondition (and (not (= ?x ?y)) (b0 ?x) (not (r0 ?x ?y)) (not (r1 ?x ?x)) (r1 ?y ?y) (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r0 ?x ?z))) (not (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r0 ?z ?x)))) (not (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r0 ?z ?y)))))
  :effect (and (r0 ?x ?y) (not (r3 ?x ?y))(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (not (r0 ?y ?z)) (not (r1 ?x ?z)) (r1 ?z ?y) (not (r3 ?x ?z))) (not (r0 ?x ?z))))(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (not (r0 ?y ?z)) (not (r1 ?x ?z)) (r1 ?z ?y) (not (r3 ?x ?z))) (r1 ?x ?z)))(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (not (r0 ?y ?z)) (not (r1 ?x ?z)) (r1 ?z ?y) (not (r3 ?x ?z))) (r3 ?x ?z)))))
 ; pick-place-g0-rm1-leaf1-ctx3: execute with g=0 r=-1; stands for offsets (g=0,r=-1) (g=-1,r=0) (g=0,r=1)
 ;   support=131 p=0.8445 lifted effects=1
 ;   other outcomes: 0.048:{-}, 0.047:{(r0 ?x ?y) (not (r1 ?x ?y)) (not (r3 ?x ?y))}, 0.035:{-} ...
 (:action pick-place-g0-rm1-leaf1-ctx3
  :parameters ( ?x - block ?y - block)
  :precondition (and (not (= ?x ?y)) (b0 ?x) (not (r0 ?x ?y)) (not (r1 ?x ?x)) (r1 ?y ?y) (not (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r0 ?z ?x)))) (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r0 ?z ?y))))
  :effect (and (r0 ?x ?y) (not (r3 ?x ?y))(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (not (r0 ?y ?z)) (not (r1 ?x ?z)) (r1 ?z ?y) (not (r3 ?x ?z))) (not (r0 ?x ?z))))(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (not (r0 ?y ?z)) (not (r1 ?x ?z)) (r1 ?z ?y) (not (r3 ?x ?z))) (r1 ?x ?z)))(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (not (r0 ?y ?z)) (not (r1 ?x ?z)) (r1 ?z ?y) (not (r3 ?x ?z))) (r3 ?x ?z)))))
 ; pick-place-g0-rm1-leaf1-ctx4: execute with g=0 r=-1; stands for offsets (g=0,r=-1) (g=-1,r=0) (g=0,r=1)
 ;   support=81 p=0.8445 lifted effects=1
 ;   other outcomes: 0.048:{-}, 0.047:{(r0 ?x ?y) (not (r1 ?x ?y)) (not (r3 ?x ?y))}, 0.035:{-} ...
 (:action pick-place-g0-rm1-leaf1-ctx4
  :parameters ( ?x - block ?y - block)
  :precondition (and (not (= ?x ?y)) (b0 ?x) (not (r0 ?x ?y)) (not (r1 ?x ?x)) (r1 ?y ?y) (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r0 ?z ?x))) (not (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r1 ?z ?x)))))
  :effect (and (r0 ?x ?y) (not (r3 ?x ?y))(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (not (r0 ?y ?z)) (not (r1 ?x ?z)) (r1 ?z ?y) (not (r3 ?x ?z))) (not (r0 ?x ?z))))(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (not (r0 ?y ?z)) (not (r1 ?x ?z)) (r1 ?z ?y) (not (r3 ?x ?z))) (r1 ?x ?z)))(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (not (r0 ?y ?z)) (not (r1 ?x ?z)) (r1 ?z ?y) (not (r3 ?x ?z))) (r3 ?x ?z)))))
 ; pick-place-g0-rm1-leaf1-ctx5: execute with g=0 r=-1; stands for offsets (g=0,r=-1) (g=-1,r=0) (g=0,r=1)
 ;   support=158 p=0.8445 lifted effects=1
 ;   other outcomes: 0.048:{-}, 0.047:{(r0 ?x ?y) (not (r1 ?x ?y)) (not (r3 ?x ?y))}, 0.035:{-} ...
 (:action pick-place-g0-rm1-leaf1-ctx5
  :parameters ( ?x - block ?y - block)
  :precondition (and (not (= ?x ?y)) (b0 ?x) (not (r0 ?x ?y)) (not (r1 ?x ?x)) (r1 ?y ?y) (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r0 ?z ?x))) (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r1 ?z ?x))))
  :effect (and (r0 ?x ?y) (not (r3 ?x ?y))(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (not (r0 ?y ?z)) (not (r1 ?x ?z)) (r1 ?z ?y) (not (r3 ?x ?z))) (not (r0 ?x ?z))))(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (not (r0 ?y ?z)) (not (r1 ?x ?z)) (r1 ?z ?y) (not (r3 ?x ?z))) (r1 ?x ?z)))(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (not (r0 ?y ?z)) (not (r1 ?x ?z)) (r1 ?z ?y) (not (r3 ?x ?z))) (r3 ?x ?z)))))
 ; pick-place-g0-rm1-leaf2-ctx1: execute with g=0 r=-1; stands for offsets (g=0,r=-1) (g=-1,r=0) (g=0,r=1)
 ;   support=59 p=0.7558 lifted effects=1
 ;   other outcomes: 0.080:{(r0 ?x ?y) (not (r3 ?x ?y))}, 0.043:{-}, 0.038:{-} ...
 (:action pick-place-g0-rm1-leaf2-ctx1
  :parameters ( ?x - block ?y - block)
  :precondition (and (not (= ?x ?y)) (b0 ?x) (not (r0 ?y ?x)) (not (r1 ?y ?y)) (r3 ?x ?y) (not (r3 ?y ?x)) (not (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r0 ?y ?z)))) (not (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r0 ?z ?x)))) (not (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r0 ?z ?y)))))
  :effect (and (r0 ?x ?y) (not (r1 ?x ?y)) (not (r3 ?x ?y))(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (not (r0 ?y ?z)) (not (r1 ?x ?z)) (r1 ?z ?y) (not (r3 ?x ?z))) (not (r0 ?x ?z))))(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (not (r0 ?y ?z)) (not (r1 ?x ?z)) (r1 ?z ?y) (not (r3 ?x ?z))) (r1 ?x ?z)))(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (not (r0 ?y ?z)) (not (r1 ?x ?z)) (r1 ?z ?y) (not (r3 ?x ?z))) (r3 ?x ?z)))))
 ; pick-place-g0-rm1-leaf2-ctx2: execute with g=0 r=-1; stands for offsets (g=0,r=-1) (g=-1,r=0) (g=0,r=1)
 ;   support=915 p=0.7558 lifted effects=1
 ;   other outcomes: 0.080:{(r0 ?x ?y) (not (r3 ?x ?y))}, 0.043:{-}, 0.038:{-} ...
 (:action pick-place-g0-rm1-leaf2-ctx2
  :parameters ( ?x - block ?y - block)
  :precondition (and (not (= ?x ?y)) (b0 ?x) (not (r0 ?y ?x)) (not (r1 ?y ?y)) (r3 ?x ?y) (r3 ?y ?x) (not (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r0 ?y ?z)))) (not (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r0 ?z ?x)))) (not (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r0 ?z ?y)))))
  :effect (and (r0 ?x ?y) (not (r1 ?x ?y)) (not (r3 ?x ?y))(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (not (r0 ?y ?z)) (not (r1 ?x ?z)) (r1 ?z ?y) (not (r3 ?x ?z))) (not (r0 ?x ?z))))(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (not (r0 ?y ?z)) (not (r1 ?x ?z)) (r1 ?z ?y) (not (r3 ?x ?z))) (r1 ?x ?z)))(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (not (r0 ?y ?z)) (not (r1 ?x ?z)) (r1 ?z ?y) (not (r3 ?x ?z))) (r3 ?x ?z)))))
 ; pick-place-g0-rm1-leaf2-ctx3: execute with g=0 r=-1; stands for offsets (g=0,r=-1) (g=-1,r=0) (g=0,r=1)
 ;   support=140 p=0.7558 lifted effects=1
 ;   other outcomes: 0.080:{(r0 ?x ?y) (not (r3 ?x ?y))}, 0.043:{-}, 0.038:{-} ...
 (:action pick-place-g0-rm1-leaf2-ctx3
  :parameters ( ?x - block ?y - block)
  :precondition (and (not (= ?x ?y)) (b0 ?x) (not (r0 ?y ?x)) (not (r1 ?y ?y)) (r3 ?x ?y) (not (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r0 ?y ?z)))) (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r0 ?z ?x))) (not (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r0 ?z ?y)))))
  :effect (and (r0 ?x ?y) (not (r1 ?x ?y)) (not (r3 ?x ?y))(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (not (r0 ?y ?z)) (not (r1 ?x ?z)) (r1 ?z ?y) (not (r3 ?x ?z))) (not (r0 ?x ?z))))(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (not (r0 ?y ?z)) (not (r1 ?x ?z)) (r1 ?z ?y) (not (r3 ?x ?z))) (r1 ?x ?z)))(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (not (r0 ?y ?z)) (not (r1 ?x ?z)) (r1 ?z ?y) (not (r3 ?x ?z))) (r3 ?x ?z)))))
 ; pick-place-g0-rm1-leaf2-ctx4: execute with g=0 r=-1; stands for offsets (g=0,r=-1) (g=-1,r=0) (g=0,r=1)
 ;   support=344 p=0.7558 lifted effects=1
 ;   other outcomes: 0.080:{(r0 ?x ?y) (not (r3 ?x ?y))}, 0.043:{-}, 0.038:{-} ...
 (:action pick-place-g0-rm1-leaf2-ctx4
  :parameters ( ?x - block ?y - block)
  :precondition (and (not (= ?x ?y)) (b0 ?x) (not (r0 ?y ?x)) (not (r1 ?y ?y)) (r3 ?x ?y) (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r0 ?y ?z))) (not (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r0 ?z ?y)))))
  :effect (and (r0 ?x ?y) (not (r1 ?x ?y)) (not (r3 ?x ?y))(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (not (r0 ?y ?z)) (not (r1 ?x ?z)) (r1 ?z ?y) (not (r3 ?x ?z))) (not (r0 ?x ?z))))(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (not (r0 ?y ?z)) (not (r1 ?x ?z)) (r1 ?z ?y) (not (r3 ?x ?z))) (r1 ?x ?z)))(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (not (r0 ?y ?z)) (not (r1 ?x ?z)) (r1 ?z ?y) (not (r3 ?x ?z))) (r3 ?x ?z)))))
 ; pick-place-g0-rm1-leaf3-ctx1: execute with g=0 r=-1; stands for offsets (g=0,r=-1) (g=-1,r=0) (g=0,r=1)
 ;   support=235 p=0.5132 lifted effects=1
 ;   other outcomes: 0.298:{-}, 0.081:{(not (r0 ?x ?y)) (r1 ?x ?x) (r3 ?x ?y)}, 0.072:{(not (r0 ?x ?y)) (r1 ?x ?y) (r3 ?x ?y)} ...
 (:action pick-place-g0-rm1-leaf3-ctx1
  :parameters ( ?x - block ?y - block)
  :precondition (and (not (= ?x ?y)) (not (b0 ?x)) (not (b0 ?y)) (not (r3 ?x ?y)) (not (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r2 ?z ?x)))))
  :effect (and (not (r0 ?x ?y)) (r1 ?x ?x) (r1 ?x ?y) (r3 ?x ?y)(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (not (r0 ?y ?z)) (not (r1 ?x ?z)) (r1 ?z ?y) (not (r3 ?x ?z))) (not (r0 ?x ?z))))(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (not (r0 ?y ?z)) (not (r1 ?x ?z)) (r1 ?z ?y) (not (r3 ?x ?z))) (r1 ?x ?z)))(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (not (r0 ?y ?z)) (not (r1 ?x ?z)) (r1 ?z ?y) (not (r3 ?x ?z))) (r3 ?x ?z)))))
 ; pick-place-g0-rm1-leaf3-ctx2: execute with g=0 r=-1; stands for offsets (g=0,r=-1) (g=-1,r=0) (g=0,r=1)
 ;   support=95 p=0.5132 lifted effects=1
 ;   other outcomes: 0.298:{-}, 0.081:{(not (r0 ?x ?y)) (r1 ?x ?x) (r3 ?x ?y)}, 0.072:{(not (r0 ?x ?y)) (r1 ?x ?y) (r3 ?x ?y)} ...
 (:action pick-place-g0-rm1-leaf3-ctx2
  :parameters ( ?x - block ?y - block)
  :precondition (and (not (= ?x ?y)) (not (b0 ?x)) (not (b0 ?y)) (not (r3 ?x ?y)) (not (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r0 ?x ?z)))) (not (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r0 ?z ?x)))) (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r2 ?z ?x))))
  :effect (and (not (r0 ?x ?y)) (r1 ?x ?x) (r1 ?x ?y) (r3 ?x ?y)(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (not (r0 ?y ?z)) (not (r1 ?x ?z)) (r1 ?z ?y) (not (r3 ?x ?z))) (not (r0 ?x ?z))))(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (not (r0 ?y ?z)) (not (r1 ?x ?z)) (r1 ?z ?y) (not (r3 ?x ?z))) (r1 ?x ?z)))(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (not (r0 ?y ?z)) (not (r1 ?x ?z)) (r1 ?z ?y) (not (r3 ?x ?z))) (r3 ?x ?z)))))
 ; pick-place-g0-rm1-leaf3-ctx3: execute with g=0 r=-1; stands for offsets (g=0,r=-1) (g=-1,r=0) (g=0,r=1)
 ;   support=57 p=0.5132 lifted effects=1
 ;   other outcomes: 0.298:{-}, 0.081:{(not (r0 ?x ?y)) (r1 ?x ?x) (r3 ?x ?y)}, 0.072:{(not (r0 ?x ?y)) (r1 ?x ?y) (r3 ?x ?y)} ...
 (:action pick-place-g0-rm1-leaf3-ctx3
  :parameters ( ?x - block ?y - block)
  :precondition (and (not (= ?x ?y)) (not (b0 ?x)) (not (b0 ?y)) (not (r3 ?x ?y)) (not (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r0 ?x ?z)))) (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r0 ?z ?x))) (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r2 ?z ?x))))
  :effect (and (not (r0 ?x ?y)) (r1 ?x ?x) (r1 ?x ?y) (r3 ?x ?y)(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (not (r0 ?y ?z)) (not (r1 ?x ?z)) (r1 ?z ?y) (not (r3 ?x ?z))) (not (r0 ?x ?z))))(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (not (r0 ?y ?z)) (not (r1 ?x ?z)) (r1 ?z ?y) (not (r3 ?x ?z))) (r1 ?x ?z)))(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (not (r0 ?y ?z)) (not (r1 ?x ?z)) (r1 ?z ?y) (not (r3 ?x ?z))) (r3 ?x ?z)))))
 ; pick-place-g0-rm1-leaf3-ctx4: execute with g=0 r=-1; stands for offsets (g=0,r=-1) (g=-1,r=0) (g=0,r=1)
 ;   support=143 p=0.5132 lifted effects=1
 ;   other outcomes: 0.298:{-}, 0.081:{(not (r0 ?x ?y)) (r1 ?x ?x) (r3 ?x ?y)}, 0.072:{(not (r0 ?x ?y)) (r1 ?x ?y) (r3 ?x ?y)} ...
 (:action pick-place-g0-rm1-leaf3-ctx4
  :parameters ( ?x - block ?y - block)
  :precondition (and (not (= ?x ?y)) (not (b0 ?x)) (not (b0 ?y)) (not (r3 ?x ?y)) (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r0 ?x ?z))) (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r2 ?z ?x))))
  :effect (and (not (r0 ?x ?y)) (r1 ?x ?x) (r1 ?x ?y) (r3 ?x ?y)(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (not (r0 ?y ?z)) (not (r1 ?x ?z)) (r1 ?z ?y) (not (r3 ?x ?z))) (not (r0 ?x ?z))))(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (not (r0 ?y ?z)) (not (r1 ?x ?z)) (r1 ?z ?y) (not (r3 ?x ?z))) (r1 ?x ?z)))(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (not (r0 ?y ?z)) (not (r1 ?x ?z)) (r1 ?z ?y) (not (r3 ?x ?z))) (r3 ?x ?z)))))
 ; pick-place-g0-rm1-leaf4-ctx1: execute with g=0 r=-1; stands for offsets (g=0,r=-1) (g=-1,r=0) (g=0,r=1)
 ;   support=124 p=0.9043 lifted effects=1
 ;   other outcomes: 0.061:{-}, 0.017:{(not (r3 ?x ?y))}, 0.013:{-} ...
 (:action pick-place-g0-rm1-leaf4-ctx1
  :parameters ( ?x - block ?y - block)
  :precondition (and (not (= ?x ?y)) (b0 ?x) (r0 ?x ?y) (not (r1 ?x ?y)) (r1 ?y ?y) (not (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r2 ?z ?x)))))
  :effect (and (r1 ?x ?y)(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (not (r0 ?y ?z)) (not (r1 ?x ?z)) (r1 ?z ?y) (not (r3 ?x ?z))) (not (r0 ?x ?z))))(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (not (r0 ?y ?z)) (not (r1 ?x ?z)) (r1 ?z ?y) (not (r3 ?x ?z))) (r1 ?x ?z)))(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (not (r0 ?y ?z)) (not (r1 ?x ?z)) (r1 ?z ?y) (not (r3 ?x ?z))) (r3 ?x ?z)))))
 ; pick-place-g0-rm1-leaf4-ctx2: execute with g=0 r=-1; stands for offsets (g=0,r=-1) (g=-1,r=0) (g=0,r=1)
 ;   support=106 p=0.9043 lifted effects=1
 ;   other outcomes: 0.061:{-}, 0.017:{(not (r3 ?x ?y))}, 0.013:{-} ...
 (:action pick-place-g0-rm1-leaf4-ctx2
  :parameters ( ?x - block ?y - block)
  :precondition (and (not (= ?x ?y)) (b0 ?x) (r0 ?x ?y) (not (r1 ?x ?y)) (r1 ?y ?y) (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r2 ?z ?x))))
  :effect (and (r1 ?x ?y)(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (not (r0 ?y ?z)) (not (r1 ?x ?z)) (r1 ?z ?y) (not (r3 ?x ?z))) (not (r0 ?x ?z))))(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (not (r0 ?y ?z)) (not (r1 ?x ?z)) (r1 ?z ?y) (not (r3 ?x ?z))) (r1 ?x ?z)))(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (not (r0 ?y ?z)) (not (r1 ?x ?z)) (r1 ?z ?y) (not (r3 ?x ?z))) (r3 ?x ?z)))))
 ; pick-place-g1-r1-leaf1-ctx1: execute with g=1 r=1; stands for offsets (g=1,r=1) (g=-1,r=-1)
 ;   support=472 p=0.7772 lifted effects=0
 ;   other outcomes: 0.082:{-}, 0.062:{(r0 ?x ?y) (not (r3 ?x ?y))}, 0.037:{-} ...
 (:action pick-place-g1-r1-leaf1-ctx1
  :parameters ( ?x - block ?y - block)
  :precondition (and (not (= ?x ?y)) (b0 ?x) (r3 ?x ?y) (r3 ?y ?x) (not (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r0 ?z ?y)))) (not (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r2 ?z ?x)))))
  :effect (and (r0 ?x ?y) (not (r1 ?x ?y)) (not (r3 ?x ?y))))
 ; pick-place-g1-r1-leaf1-ctx2: execute with g=1 r=1; stands for offsets (g=1,r=1) (g=-1,r=-1)
 ;   support=1037 p=0.7772 lifted effects=0
 ;   other outcomes: 0.082:{-}, 0.062:{(r0 ?x ?y) (not (r3 ?x ?y))}, 0.037:{-} ...
 (:action pick-place-g1-r1-leaf1-ctx2
  :parameters ( ?x - block ?y - block)
  :precondition (and (not (= ?x ?y)) (b0 ?x) (r3 ?x ?y) (r3 ?y ?x) (not (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r0 ?x ?z)))) (not (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r0 ?z ?x)))) (not (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r0 ?z ?y)))) (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r2 ?z ?x))))
  :effect (and (r0 ?x ?y) (not (r1 ?x ?y)) (not (r3 ?x ?y))))
 ; pick-place-g1-r1-leaf1-ctx3: execute with g=1 r=1; stands for offsets (g=1,r=1) (g=-1,r=-1)
 ;   support=237 p=0.7772 lifted effects=0
 ;   other outcomes: 0.082:{-}, 0.062:{(r0 ?x ?y) (not (r3 ?x ?y))}, 0.037:{-} ...
 (:action pick-place-g1-r1-leaf1-ctx3
  :parameters ( ?x - block ?y - block)
  :precondition (and (not (= ?x ?y)) (b0 ?x) (r3 ?x ?y) (r3 ?y ?x) (not (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r0 ?x ?z)))) (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r0 ?z ?x))) (not (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r0 ?z ?y)))) (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r2 ?z ?x))))
  :effect (and (r0 ?x ?y) (not (r1 ?x ?y)) (not (r3 ?x ?y))))
 ; pick-place-g1-r1-leaf1-ctx4: execute with g=1 r=1; stands for offsets (g=1,r=1) (g=-1,r=-1)
 ;   support=319 p=0.7772 lifted effects=0
 ;   other outcomes: 0.082:{-}, 0.062:{(r0 ?x ?y) (not (r3 ?x ?y))}, 0.037:{-} ...
 (:action pick-place-g1-r1-leaf1-ctx4
  :parameters ( ?x - block ?y - block)
  :precondition (and (not (= ?x ?y)) (b0 ?x) (r3 ?x ?y) (r3 ?y ?x) (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r0 ?x ?z))) (not (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r0 ?z ?y)))) (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r2 ?z ?x))))
  :effect (and (r0 ?x ?y) (not (r1 ?x ?y)) (not (r3 ?x ?y))))
 ; pick-place-g1-r1-leaf2: execute with g=1 r=1; stands for offsets (g=1,r=1) (g=-1,r=-1)
 ;   support=273 p=0.6667 lifted effects=0
 ;   other outcomes: 0.092:{-}, 0.073:{(r0 ?x ?y) (not (r1 ?x ?y)) (not (r3 ?x ?y))}, 0.066:{(not (r3 ?x ?y))} ...
 (:action pick-place-g1-r1-leaf2
  :parameters ( ?x - block ?y - block)
  :precondition (and (not (= ?x ?y)) (b0 ?x) (r3 ?x ?y) (r3 ?y ?x) (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r0 ?z ?y))))
  :effect (and (r0 ?x ?y) (not (r3 ?x ?y))))
 ; pick-place-g1-r0-leaf1-ctx1: execute with g=1 r=0; stands for offsets (g=1,r=0)
 ;   support=162 p=0.7635 lifted effects=0
 ;   other outcomes: 0.108:{-}, 0.040:{(r0 ?x ?y) (not (r1 ?x ?y)) (not (r3 ?x ?y))}, 0.037:{-} ...
 (:action pick-place-g1-r0-leaf1-ctx1
  :parameters ( ?x - block ?y - block)
  :precondition (and (not (= ?x ?y)) (b0 ?x) (r1 ?y ?y) (r3 ?x ?y) (not (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r2 ?z ?x)))))
  :effect (and (r0 ?x ?y) (not (r3 ?x ?y))))
 ; pick-place-g1-r0-leaf1-ctx2: execute with g=1 r=0; stands for offsets (g=1,r=0)
 ;   support=350 p=0.7635 lifted effects=0
 ;   other outcomes: 0.108:{-}, 0.040:{(r0 ?x ?y) (not (r1 ?x ?y)) (not (r3 ?x ?y))}, 0.037:{-} ...
 (:action pick-place-g1-r0-leaf1-ctx2
  :parameters ( ?x - block ?y - block)
  :precondition (and (not (= ?x ?y)) (b0 ?x) (r1 ?y ?y) (r3 ?x ?y) (not (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r0 ?x ?z)))) (not (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r0 ?z ?y)))) (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r2 ?z ?x))))
  :effect (and (r0 ?x ?y) (not (r3 ?x ?y))))
 ; pick-place-g1-r0-leaf1-ctx3: execute with g=1 r=0; stands for offsets (g=1,r=0)
 ;   support=63 p=0.7635 lifted effects=0
 ;   other outcomes: 0.108:{-}, 0.040:{(r0 ?x ?y) (not (r1 ?x ?y)) (not (r3 ?x ?y))}, 0.037:{-} ...
 (:action pick-place-g1-r0-leaf1-ctx3
  :parameters ( ?x - block ?y - block)
  :precondition (and (not (= ?x ?y)) (b0 ?x) (r1 ?y ?y) (r3 ?x ?y) (not (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r0 ?x ?z)))) (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r0 ?z ?y))) (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r2 ?z ?x))))
  :effect (and (r0 ?x ?y) (not (r3 ?x ?y))))
 ; pick-place-g1-r0-leaf1-ctx4: execute with g=1 r=0; stands for offsets (g=1,r=0)
 ;   support=93 p=0.7635 lifted effects=0
 ;   other outcomes: 0.108:{-}, 0.040:{(r0 ?x ?y) (not (r1 ?x ?y)) (not (r3 ?x ?y))}, 0.037:{-} ...
 (:action pick-place-g1-r0-leaf1-ctx4
  :parameters ( ?x - block ?y - block)
  :precondition (and (not (= ?x ?y)) (b0 ?x) (r1 ?y ?y) (r3 ?x ?y) (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r0 ?x ?z))) (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r2 ?z ?x))))
  :effect (and (r0 ?x ?y) (not (r3 ?x ?y))))
 ; pick-place-g1-r0-leaf2-ctx1: execute with g=1 r=0; stands for offsets (g=1,r=0)
 ;   support=88 p=0.6621 lifted effects=0
 ;   other outcomes: 0.136:{(r0 ?x ?y) (not (r3 ?x ?y))}, 0.072:{-}, 0.058:{-} ...
 (:action pick-place-g1-r0-leaf2-ctx1
  :parameters ( ?x - block ?y - block)
  :precondition (and (not (= ?x ?y)) (b0 ?x) (not (r0 ?x ?y)) (not (r1 ?y ?y)) (r3 ?y ?x) (not (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r2 ?z ?x)))))
  :effect (and (r0 ?x ?y) (not (r1 ?x ?y)) (not (r3 ?x ?y))))
 ; pick-place-g1-r0-leaf2-ctx2: execute with g=1 r=0; stands for offsets (g=1,r=0)
 ;   support=238 p=0.6621 lifted effects=0
 ;   other outcomes: 0.136:{(r0 ?x ?y) (not (r3 ?x ?y))}, 0.072:{-}, 0.058:{-} ...
 (:action pick-place-g1-r0-leaf2-ctx2
  :parameters ( ?x - block ?y - block)
  :precondition (and (not (= ?x ?y)) (b0 ?x) (not (r0 ?x ?y)) (not (r1 ?y ?y)) (r3 ?y ?x) (not (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r0 ?y ?z)))) (not (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r0 ?z ?y)))) (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r2 ?z ?x))))
  :effect (and (r0 ?x ?y) (not (r1 ?x ?y)) (not (r3 ?x ?y))))
 ; pick-place-g1-r0-leaf2-ctx3: execute with g=1 r=0; stands for offsets (g=1,r=0)
 ;   support=60 p=0.6621 lifted effects=0
 ;   other outcomes: 0.136:{(r0 ?x ?y) (not (r3 ?x ?y))}, 0.072:{-}, 0.058:{-} ...
 (:action pick-place-g1-r0-leaf2-ctx3
  :parameters ( ?x - block ?y - block)
  :precondition (and (not (= ?x ?y)) (b0 ?x) (not (r0 ?x ?y)) (not (r1 ?y ?y)) (r3 ?y ?x) (not (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r0 ?y ?z)))) (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r0 ?z ?y))) (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r2 ?z ?x))))
  :effect (and (r0 ?x ?y) (not (r1 ?x ?y)) (not (r3 ?x ?y))))
 ; pick-place-g1-r0-leaf2-ctx4: execute with g=1 r=0; stands for offsets (g=1,r=0)
 ;   support=129 p=0.6621 lifted effects=0
 ;   other outcomes: 0.136:{(r0 ?x ?y) (not (r3 ?x ?y))}, 0.072:{-}, 0.058:{-} ...
 (:action pick-place-g1-r0-leaf2-ctx4
  :parameters ( ?x - block ?y - block)
  :precondition (and (not (= ?x ?y)) (b0 ?x) (not (r0 ?x ?y)) (not (r1 ?y ?y)) (r3 ?y ?x) (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r0 ?y ?z))) (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r2 ?z ?x))))
  :effect (and (r0 ?x ?y) (not (r1 ?x ?y)) (not (r3 ?x ?y))))
 ; pick-place-g1-rm1-leaf1-ctx1: execute with g=1 r=-1; stands for offsets (g=1,r=-1)
 ;   support=95 p=0.6518 lifted effects=0
 ;   other outcomes: 0.118:{-}, 0.091:{-}, 0.050:{(r0 ?x ?y) (not (r1 ?x ?y)) (not (r3 ?x ?y))} ...
 (:action pick-place-g1-rm1-leaf1-ctx1
  :parameters ( ?x - block ?y - block)
  :precondition (and (not (= ?x ?y)) (b0 ?x) (b0 ?y) (r1 ?x ?y) (r3 ?y ?x) (not (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r2 ?z ?x)))))
  :effect (and (r0 ?x ?y) (not (r3 ?x ?y))))
 ; pick-place-g1-rm1-leaf1-ctx2: execute with g=1 r=-1; stands for offsets (g=1,r=-1)
 ;   support=275 p=0.6518 lifted effects=0
 ;   other outcomes: 0.118:{-}, 0.091:{-}, 0.050:{(r0 ?x ?y) (not (r1 ?x ?y)) (not (r3 ?x ?y))} ...
 (:action pick-place-g1-rm1-leaf1-ctx2
  :parameters ( ?x - block ?y - block)
  :precondition (and (not (= ?x ?y)) (b0 ?x) (b0 ?y) (r1 ?x ?y) (r3 ?y ?x) (not (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r0 ?x ?z)))) (not (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r0 ?z ?x)))) (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r2 ?z ?x))))
  :effect (and (r0 ?x ?y) (not (r3 ?x ?y))))
 ; pick-place-g1-rm1-leaf1-ctx3: execute with g=1 r=-1; stands for offsets (g=1,r=-1)
 ;   support=55 p=0.6518 lifted effects=0
 ;   other outcomes: 0.118:{-}, 0.091:{-}, 0.050:{(r0 ?x ?y) (not (r1 ?x ?y)) (not (r3 ?x ?y))} ...
 (:action pick-place-g1-rm1-leaf1-ctx3
  :parameters ( ?x - block ?y - block)
  :precondition (and (not (= ?x ?y)) (b0 ?x) (b0 ?y) (r1 ?x ?y) (r3 ?y ?x) (not (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r0 ?x ?z)))) (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r0 ?z ?x))) (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r2 ?z ?x))))
  :effect (and (r0 ?x ?y) (not (r3 ?x ?y))))
 ; pick-place-g1-rm1-leaf1-ctx4: execute with g=1 r=-1; stands for offsets (g=1,r=-1)
 ;   support=92 p=0.6518 lifted effects=0
 ;   other outcomes: 0.118:{-}, 0.091:{-}, 0.050:{(r0 ?x ?y) (not (r1 ?x ?y)) (not (r3 ?x ?y))} ...
 (:action pick-place-g1-rm1-leaf1-ctx4
  :parameters ( ?x - block ?y - block)
  :precondition (and (not (= ?x ?y)) (b0 ?x) (b0 ?y) (r1 ?x ?y) (r3 ?y ?x) (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r0 ?x ?z))) (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r2 ?z ?x))))
  :effect (and (r0 ?x ?y) (not (r3 ?x ?y))))
 ; pick-place-g1-rm1-leaf2-ctx1: execute with g=1 r=-1; stands for offsets (g=1,r=-1)
 ;   support=86 p=0.6444 lifted effects=0
 ;   other outcomes: 0.298:{(not (r0 ?x ?y)) (r1 ?x ?y) (r3 ?x ?y)}, 0.029:{-}, 0.016:{-} ...
 (:action pick-place-g1-rm1-leaf2-ctx1
  :parameters ( ?x - block ?y - block)
  :precondition (and (not (= ?x ?y)) (b0 ?x) (not (b0 ?y)) (not (r1 ?x ?y)))
  :effect (and (r1 ?x ?y)))
 ; pick-place-g1-rm1-leaf2-ctx2: execute with g=1 r=-1; stands for offsets (g=1,r=-1)
 ;   support=129 p=0.6444 lifted effects=0
 ;   other outcomes: 0.298:{(not (r0 ?x ?y)) (r1 ?x ?y) (r3 ?x ?y)}, 0.029:{-}, 0.016:{-} ...
 (:action pick-place-g1-rm1-leaf2-ctx2
  :parameters ( ?x - block ?y - block)
  :precondition (and (not (= ?x ?y)) (b0 ?x) (b0 ?y) (not (r1 ?x ?y)) (not (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r1 ?z ?y)))))
  :effect (and (r1 ?x ?y)))
 ; pick-place-g1-rm1-leaf2-ctx3: execute with g=1 r=-1; stands for offsets (g=1,r=-1)
 ;   support=100 p=0.6444 lifted effects=0
 ;   other outcomes: 0.298:{(not (r0 ?x ?y)) (r1 ?x ?y) (r3 ?x ?y)}, 0.029:{-}, 0.016:{-} ...
 (:action pick-place-g1-rm1-leaf2-ctx3
  :parameters ( ?x - block ?y - block)
  :precondition (and (not (= ?x ?y)) (b0 ?x) (b0 ?y) (not (r1 ?x ?y)) (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r1 ?z ?y))))
  :effect (and (r1 ?x ?y)))
 ; put-down-g0-leaf1-ctx1: execute with g=0 r=2; stands for offsets (g=0,r=2)
 ;   support=182 p=0.9847 lifted effects=3
 ;   other outcomes: 0.007:{-}, 0.007:{(r1 ?x ?x)}, 0.001:{(not (r1 ?x ?x))}
 (:action put-down-g0-leaf1-ctx1
  :parameters ( ?x - block)
  :precondition (and (b0 ?x) (exists (?z - block)
 (and (not (= ?z ?x)) (r0 ?x ?z))) (not (exists (?z - block)
 (and (not (= ?z ?x)) (r0 ?z ?x)))) (not (exists (?z - block)
 (and (not (= ?z ?x)) (r1 ?x ?z)))))
  :effect (and(forall (?z - block) (when (and (not (= ?z ?x)) (not (r1 ?x ?z)) (not (r3 ?x ?z))) (not (r0 ?x ?z))))(forall (?z - block) (when (and (not (= ?z ?x)) (not (r1 ?x ?z)) (not (r3 ?x ?z))) (r1 ?x ?z)))(forall (?z - block) (when (and (not (= ?z ?x)) (not (r1 ?x ?z)) (not (r3 ?x ?z))) (r3 ?x ?z)))(forall (?z - block) (when (and (not (= ?z ?x)) (r0 ?x ?z) (not (r1 ?x ?x)) (r1 ?x ?z) (not (r3 ?x ?z)) (r3 ?z ?x)) (not (r0 ?x ?z))))(forall (?z - block) (when (and (not (= ?z ?x)) (r0 ?x ?z) (not (r1 ?x ?x)) (r1 ?x ?z) (not (r3 ?x ?z)) (r3 ?z ?x)) (r3 ?x ?z)))(forall (?z - block ?w - block) (when (and (not (= ?z ?x)) (not (= ?w ?x)) (not (= ?w ?z)) (r0 ?z ?w) (r1 ?z ?w) (not (r3 ?z ?w)) (not (r3 ?z ?x))) (not (r0 ?z ?w))))(forall (?z - block ?w - block) (when (and (not (= ?z ?x)) (not (= ?w ?x)) (not (= ?w ?z)) (r0 ?z ?w) (r1 ?z ?w) (not (r3 ?z ?w)) (not (r3 ?z ?x))) (r3 ?z ?w)))))
 ; put-down-g0-leaf1-ctx2: execute with g=0 r=2; stands for offsets (g=0,r=2)
 ;   support=409 p=0.9847 lifted effects=3
 ;   other outcomes: 0.007:{-}, 0.007:{(r1 ?x ?x)}, 0.001:{(not (r1 ?x ?x))}
 (:action put-down-g0-leaf1-ctx2
  :parameters ( ?x - block)
  :precondition (and (b0 ?x) (exists (?z - block)
 (and (not (= ?z ?x)) (r0 ?x ?z))) (not (exists (?z - block)
 (and (not (= ?z ?x)) (r0 ?z ?x)))) (exists (?z - block)
 (and (not (= ?z ?x)) (r1 ?x ?z))))
  :effect (and(forall (?z - block) (when (and (not (= ?z ?x)) (not (r1 ?x ?z)) (not (r3 ?x ?z))) (not (r0 ?x ?z))))(forall (?z - block) (when (and (not (= ?z ?x)) (not (r1 ?x ?z)) (not (r3 ?x ?z))) (r1 ?x ?z)))(forall (?z - block) (when (and (not (= ?z ?x)) (not (r1 ?x ?z)) (not (r3 ?x ?z))) (r3 ?x ?z)))(forall (?z - block) (when (and (not (= ?z ?x)) (r0 ?x ?z) (not (r1 ?x ?x)) (r1 ?x ?z) (not (r3 ?x ?z)) (r3 ?z ?x)) (not (r0 ?x ?z))))(forall (?z - block) (when (and (not (= ?z ?x)) (r0 ?x ?z) (not (r1 ?x ?x)) (r1 ?x ?z) (not (r3 ?x ?z)) (r3 ?z ?x)) (r3 ?x ?z)))(forall (?z - block ?w - block) (when (and (not (= ?z ?x)) (not (= ?w ?x)) (not (= ?w ?z)) (r0 ?z ?w) (r1 ?z ?w) (not (r3 ?z ?w)) (not (r3 ?z ?x))) (not (r0 ?z ?w))))(forall (?z - block ?w - block) (when (and (not (= ?z ?x)) (not (= ?w ?x)) (not (= ?w ?z)) (r0 ?z ?w) (r1 ?z ?w) (not (r3 ?z ?w)) (not (r3 ?z ?x))) (r3 ?z ?w)))))
 ; put-down-g0-leaf1-ctx3: execute with g=0 r=2; stands for offsets (g=0,r=2)
 ;   support=126 p=0.9847 lifted effects=3
 ;   other outcomes: 0.007:{-}, 0.007:{(r1 ?x ?x)}, 0.001:{(not (r1 ?x ?x))}
 (:action put-down-g0-leaf1-ctx3
  :parameters ( ?x - block)
  :precondition (and (b0 ?x) (exists (?z - block)
 (and (not (= ?z ?x)) (r0 ?x ?z))) (exists (?z - block)
 (and (not (= ?z ?x)) (r0 ?z ?x))))
  :effect (and(forall (?z - block) (when (and (not (= ?z ?x)) (not (r1 ?x ?z)) (not (r3 ?x ?z))) (not (r0 ?x ?z))))(forall (?z - block) (when (and (not (= ?z ?x)) (not (r1 ?x ?z)) (not (r3 ?x ?z))) (r1 ?x ?z)))(forall (?z - block) (when (and (not (= ?z ?x)) (not (r1 ?x ?z)) (not (r3 ?x ?z))) (r3 ?x ?z)))(forall (?z - block) (when (and (not (= ?z ?x)) (r0 ?x ?z) (not (r1 ?x ?x)) (r1 ?x ?z) (not (r3 ?x ?z)) (r3 ?z ?x)) (not (r0 ?x ?z))))(forall (?z - block) (when (and (not (= ?z ?x)) (r0 ?x ?z) (not (r1 ?x ?x)) (r1 ?x ?z) (not (r3 ?x ?z)) (r3 ?z ?x)) (r3 ?x ?z)))(forall (?z - block ?w - block) (when (and (not (= ?z ?x)) (not (= ?w ?x)) (not (= ?w ?z)) (r0 ?z ?w) (r1 ?z ?w) (not (r3 ?z ?w)) (not (r3 ?z ?x))) (not (r0 ?z ?w))))(forall (?z - block ?w - block) (when (and (not (= ?z ?x)) (not (= ?w ?x)) (not (= ?w ?z)) (r0 ?z ?w) (r1 ?z ?w) (not (r3 ?z ?w)) (not (r3 ?z ?x))) (r3 ?z ?w)))))
 ; put-down-g0-leaf2-ctx1: execute with g=0 r=2; stands for offsets (g=0,r=2)
 ;   support=520 p=0.9889 lifted effects=3
 ;   other outcomes: 0.008:{-}, 0.003:{-}
 (:action put-down-g0-leaf2-ctx1
  :parameters ( ?x - block)
  :precondition (and (not (b0 ?x)) (exists (?z - block)
 (and (not (= ?z ?x)) (r0 ?x ?z))) (not (exists (?z - block)
 (and (not (= ?z ?x)) (r0 ?z ?x)))))
  :effect (and (r1 ?x ?x)(forall (?z - block) (when (and (not (= ?z ?x)) (not (r1 ?x ?z)) (not (r3 ?x ?z))) (not (r0 ?x ?z))))(forall (?z - block) (when (and (not (= ?z ?x)) (not (r1 ?x ?z)) (not (r3 ?x ?z))) (r1 ?x ?z)))(forall (?z - block) (when (and (not (= ?z ?x)) (not (r1 ?x ?z)) (not (r3 ?x ?z))) (r3 ?x ?z)))(forall (?z - block) (when (and (not (= ?z ?x)) (r0 ?x ?z) (not (r1 ?x ?x)) (r1 ?x ?z) (not (r3 ?x ?z)) (r3 ?z ?x)) (not (r0 ?x ?z))))(forall (?z - block) (when (and (not (= ?z ?x)) (r0 ?x ?z) (not (r1 ?x ?x)) (r1 ?x ?z) (not (r3 ?x ?z)) (r3 ?z ?x)) (r3 ?x ?z)))(forall (?z - block ?w - block) (when (and (not (= ?z ?x)) (not (= ?w ?x)) (not (= ?w ?z)) (r0 ?z ?w) (r1 ?z ?w) (not (r3 ?z ?w)) (not (r3 ?z ?x))) (not (r0 ?z ?w))))(forall (?z - block ?w - block) (when (and (not (= ?z ?x)) (not (= ?w ?x)) (not (= ?w ?z)) (r0 ?z ?w) (r1 ?z ?w) (not (r3 ?z ?w)) (not (r3 ?z ?x))) (r3 ?z ?w)))))
 ; put-down-g0-leaf2-ctx2: execute with g=0 r=2; stands for offsets (g=0,r=2)
 ;   support=110 p=0.9889 lifted effects=3
 ;   other outcomes: 0.008:{-}, 0.003:{-}
 (:action put-down-g0-leaf2-ctx2
  :parameters ( ?x - block)
  :precondition (and (not (b0 ?x)) (exists (?z - block)
 (and (not (= ?z ?x)) (r0 ?x ?z))) (exists (?z - block)
 (and (not (= ?z ?x)) (r0 ?z ?x))))
  :effect (and (r1 ?x ?x)(forall (?z - block) (when (and (not (= ?z ?x)) (not (r1 ?x ?z)) (not (r3 ?x ?z))) (not (r0 ?x ?z))))(forall (?z - block) (when (and (not (= ?z ?x)) (not (r1 ?x ?z)) (not (r3 ?x ?z))) (r1 ?x ?z)))(forall (?z - block) (when (and (not (= ?z ?x)) (not (r1 ?x ?z)) (not (r3 ?x ?z))) (r3 ?x ?z)))(forall (?z - block) (when (and (not (= ?z ?x)) (r0 ?x ?z) (not (r1 ?x ?x)) (r1 ?x ?z) (not (r3 ?x ?z)) (r3 ?z ?x)) (not (r0 ?x ?z))))(forall (?z - block) (when (and (not (= ?z ?x)) (r0 ?x ?z) (not (r1 ?x ?x)) (r1 ?x ?z) (not (r3 ?x ?z)) (r3 ?z ?x)) (r3 ?x ?z)))(forall (?z - block ?w - block) (when (and (not (= ?z ?x)) (not (= ?w ?x)) (not (= ?w ?z)) (r0 ?z ?w) (r1 ?z ?w) (not (r3 ?z ?w)) (not (r3 ?z ?x))) (not (r0 ?z ?w))))(forall (?z - block ?w - block) (when (and (not (= ?z ?x)) (not (= ?w ?x)) (not (= ?w ?z)) (r0 ?z ?w) (r1 ?z ?w) (not (r3 ?z ?w)) (not (r3 ?z ?x))) (r3 ?z ?w)))))
 ; pick-place-gm1-r1-leaf1-ctx1: execute with g=-1 r=1; stands for offsets (g=-1,r=1)
 ;   support=137 p=0.6502 lifted effects=0
 ;   other outcomes: 0.099:{-}, 0.099:{-}, 0.046:{(r0 ?x ?y) (not (r1 ?x ?y)) (not (r3 ?x ?y))} ...
 (:action pick-place-gm1-r1-leaf1-ctx1
  :parameters ( ?x - block ?y - block)
  :precondition (and (not (= ?x ?y)) (b0 ?x) (b0 ?y) (not (r0 ?x ?y)) (not (r0 ?y ?x)) (not (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r1 ?z ?y)))))
  :effect (and (not (r3 ?x ?y))))
 ; pick-place-gm1-r1-leaf1-ctx2: execute with g=-1 r=1; stands for offsets (g=-1,r=1)
 ;   support=285 p=0.6502 lifted effects=0
 ;   other outcomes: 0.099:{-}, 0.099:{-}, 0.046:{(r0 ?x ?y) (not (r1 ?x ?y)) (not (r3 ?x ?y))} ...
 (:action pick-place-gm1-r1-leaf1-ctx2
  :parameters ( ?x - block ?y - block)
  :precondition (and (not (= ?x ?y)) (b0 ?x) (b0 ?y) (not (r0 ?x ?y)) (not (r0 ?y ?x)) (not (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r0 ?x ?z)))) (not (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r0 ?z ?x)))) (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r1 ?z ?y))))
  :effect (and (not (r3 ?x ?y))))
 ; pick-place-gm1-r1-leaf1-ctx3: execute with g=-1 r=1; stands for offsets (g=-1,r=1)
 ;   support=71 p=0.6502 lifted effects=0
 ;   other outcomes: 0.099:{-}, 0.099:{-}, 0.046:{(r0 ?x ?y) (not (r1 ?x ?y)) (not (r3 ?x ?y))} ...
 (:action pick-place-gm1-r1-leaf1-ctx3
  :parameters ( ?x - block ?y - block)
  :precondition (and (not (= ?x ?y)) (b0 ?x) (b0 ?y) (not (r0 ?x ?y)) (not (r0 ?y ?x)) (not (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r0 ?x ?z)))) (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r0 ?z ?x))) (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r1 ?z ?y))))
  :effect (and (not (r3 ?x ?y))))
 ; pick-place-gm1-r1-leaf1-ctx4: execute with g=-1 r=1; stands for offsets (g=-1,r=1)
 ;   support=93 p=0.6502 lifted effects=0
 ;   other outcomes: 0.099:{-}, 0.099:{-}, 0.046:{(r0 ?x ?y) (not (r1 ?x ?y)) (not (r3 ?x ?y))} ...
 (:action pick-place-gm1-r1-leaf1-ctx4
  :parameters ( ?x - block ?y - block)
  :precondition (and (not (= ?x ?y)) (b0 ?x) (b0 ?y) (not (r0 ?x ?y)) (not (r0 ?y ?x)) (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r0 ?x ?z))) (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r1 ?z ?y))))
  :effect (and (not (r3 ?x ?y))))
 ; pick-place-gm1-r1-leaf2-ctx1: execute with g=-1 r=1; stands for offsets (g=-1,r=1)
 ;   support=124 p=0.6630 lifted effects=0
 ;   other outcomes: 0.149:{(not (r0 ?x ?y))}, 0.072:{(not (r0 ?x ?y)) (r1 ?x ?y) (r3 ?x ?y)}, 0.040:{-} ...
 (:action pick-place-gm1-r1-leaf2-ctx1
  :parameters ( ?x - block ?y - block)
  :precondition (and (not (= ?x ?y)) (b0 ?x) (b0 ?y) (r0 ?x ?y) (not (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r2 ?z ?x)))))
  :effect (and (not (r0 ?x ?y)) (r1 ?x ?y)))
 ; pick-place-gm1-r1-leaf2-ctx2: execute with g=-1 r=1; stands for offsets (g=-1,r=1)
 ;   support=91 p=0.6630 lifted effects=0
 ;   other outcomes: 0.149:{(not (r0 ?x ?y))}, 0.072:{(not (r0 ?x ?y)) (r1 ?x ?y) (r3 ?x ?y)}, 0.040:{-} ...
 (:action pick-place-gm1-r1-leaf2-ctx2
  :parameters ( ?x - block ?y - block)
  :precondition (and (not (= ?x ?y)) (b0 ?x) (b0 ?y) (r0 ?x ?y) (not (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r0 ?x ?z)))) (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r2 ?z ?x))))
  :effect (and (not (r0 ?x ?y)) (r1 ?x ?y)))
 ; pick-place-gm1-r1-leaf2-ctx3: execute with g=-1 r=1; stands for offsets (g=-1,r=1)
 ;   support=61 p=0.6630 lifted effects=0
 ;   other outcomes: 0.149:{(not (r0 ?x ?y))}, 0.072:{(not (r0 ?x ?y)) (r1 ?x ?y) (r3 ?x ?y)}, 0.040:{-} ...
 (:action pick-place-gm1-r1-leaf2-ctx3
  :parameters ( ?x - block ?y - block)
  :precondition (and (not (= ?x ?y)) (b0 ?x) (b0 ?y) (r0 ?x ?y) (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r0 ?x ?z))) (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r2 ?z ?x))))
  :effect (and (not (r0 ?x ?y)) (r1 ?x ?y)))
 ; pick-place-gm1-r1-leaf3-ctx1: execute with g=-1 r=1; stands for offsets (g=-1,r=1)
 ;   support=76 p=0.5631 lifted effects=0
 ;   other outcomes: 0.359:{(not (r0 ?x ?y)) (r1 ?x ?y) (r3 ?x ?y)}, 0.024:{(not (r0 ?x ?y))}, 0.015:{(not (r0 ?x ?y)) (r1 ?x ?x) (r3 ?x ?y)} ...
 (:action pick-place-gm1-r1-leaf3-ctx1
  :parameters ( ?x - block ?y - block)
  :precondition (and (not (= ?x ?y)) (b0 ?x) (not (b0 ?y)) (r0 ?x ?y) (not (r1 ?x ?y)))
  :effect (and (not (r0 ?x ?y)) (r3 ?x ?y)))
 ; pick-place-gm1-r1-leaf3-ctx2: execute with g=-1 r=1; stands for offsets (g=-1,r=1)
 ;   support=68 p=0.5631 lifted effects=0
 ;   other outcomes: 0.359:{(not (r0 ?x ?y)) (r1 ?x ?y) (r3 ?x ?y)}, 0.024:{(not (r0 ?x ?y))}, 0.015:{(not (r0 ?x ?y)) (r1 ?x ?x) (r3 ?x ?y)} ...
 (:action pick-place-gm1-r1-leaf3-ctx2
  :parameters ( ?x - block ?y - block)
  :precondition (and (not (= ?x ?y)) (b0 ?x) (not (b0 ?y)) (r0 ?x ?y) (r1 ?x ?y) (not (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r2 ?z ?x)))))
  :effect (and (not (r0 ?x ?y)) (r3 ?x ?y)))
 ; pick-place-gm1-r1-leaf3-ctx3: execute with g=-1 r=1; stands for offsets (g=-1,r=1)
 ;   support=62 p=0.5631 lifted effects=0
 ;   other outcomes: 0.359:{(not (r0 ?x ?y)) (r1 ?x ?y) (r3 ?x ?y)}, 0.024:{(not (r0 ?x ?y))}, 0.015:{(not (r0 ?x ?y)) (r1 ?x ?x) (r3 ?x ?y)} ...
 (:action pick-place-gm1-r1-leaf3-ctx3
  :parameters ( ?x - block ?y - block)
  :precondition (and (not (= ?x ?y)) (b0 ?x) (not (b0 ?y)) (r0 ?x ?y) (r1 ?x ?y) (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r2 ?z ?x))))
  :effect (and (not (r0 ?x ?y)) (r3 ?x ?y)))
)
