; Domain learned by symbolic.operators from binarised Relational DeepSym symbols.
; 4 object-symbol bits, 4 relation heads, 18 operators.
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
 ; pick-place-g0-r1-leaf1: execute with g=0 r=1; stands for offsets (g=0,r=1) (g=0,r=-1)
 ;   support=1713 p=0.7945 lifted effects=3
 ;   other outcomes: 0.075:{(r1 ?x ?x)}, 0.055:{(r0 ?x ?y) (not (r1 ?x ?y)) (not (r3 ?x ?y))}, 0.032:{-} ...
 (:action pick-place-g0-r1-leaf1
  :parameters ( ?x - block ?y - block)
  :precondition (and (not (= ?x ?y)) (not (r0 ?x ?y)) (not (r1 ?x ?x)) (r1 ?y ?y))
  :effect (and (r0 ?x ?y) (not (r3 ?x ?y))(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (not (r0 ?y ?z)) (not (r1 ?z ?x)) (r3 ?x ?z) (not (r3 ?z ?x))) (r0 ?z ?y)))(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (not (r0 ?y ?z)) (not (r1 ?z ?x)) (r3 ?x ?z) (not (r3 ?z ?x))) (not (r3 ?z ?y))))(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (not (r0 ?z ?y)) (not (r1 ?x ?z)) (not (r3 ?x ?z)) (r3 ?y ?z)) (not (r0 ?x ?z))))(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (not (r0 ?z ?y)) (not (r1 ?x ?z)) (not (r3 ?x ?z)) (r3 ?y ?z)) (r1 ?x ?z)))(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (not (r0 ?z ?y)) (not (r1 ?x ?z)) (not (r3 ?x ?z)) (r3 ?y ?z)) (r3 ?x ?z)))(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (r0 ?x ?z) (not (r0 ?y ?z)) (r1 ?x ?z) (not (r3 ?x ?z))) (not (r0 ?x ?z))))(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (r0 ?x ?z) (not (r0 ?y ?z)) (r1 ?x ?z) (not (r3 ?x ?z))) (r3 ?x ?z)))))
 ; pick-place-g0-r1-leaf2: execute with g=0 r=1; stands for offsets (g=0,r=1) (g=0,r=-1)
 ;   support=1700 p=0.7565 lifted effects=3
 ;   other outcomes: 0.101:{-}, 0.052:{-}, 0.048:{(r0 ?x ?y) (not (r1 ?x ?x)) (not (r3 ?x ?y))} ...
 (:action pick-place-g0-r1-leaf2
  :parameters ( ?x - block ?y - block)
  :precondition (and (not (= ?x ?y)) (b0 ?y) (not (r0 ?y ?x)) (r1 ?x ?x))
  :effect (and (r0 ?x ?y) (not (r1 ?x ?x)) (not (r1 ?x ?y)) (not (r3 ?x ?y))(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (not (r0 ?y ?z)) (not (r1 ?z ?x)) (r3 ?x ?z) (not (r3 ?z ?x))) (r0 ?z ?y)))(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (not (r0 ?y ?z)) (not (r1 ?z ?x)) (r3 ?x ?z) (not (r3 ?z ?x))) (not (r3 ?z ?y))))(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (not (r0 ?z ?y)) (not (r1 ?x ?z)) (not (r3 ?x ?z)) (r3 ?y ?z)) (not (r0 ?x ?z))))(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (not (r0 ?z ?y)) (not (r1 ?x ?z)) (not (r3 ?x ?z)) (r3 ?y ?z)) (r1 ?x ?z)))(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (not (r0 ?z ?y)) (not (r1 ?x ?z)) (not (r3 ?x ?z)) (r3 ?y ?z)) (r3 ?x ?z)))(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (r0 ?x ?z) (not (r0 ?y ?z)) (r1 ?x ?z) (not (r3 ?x ?z))) (not (r0 ?x ?z))))(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (r0 ?x ?z) (not (r0 ?y ?z)) (r1 ?x ?z) (not (r3 ?x ?z))) (r3 ?x ?z)))))
 ; pick-place-g0-r1-leaf3: execute with g=0 r=1; stands for offsets (g=0,r=1) (g=0,r=-1)
 ;   support=1375 p=0.7513 lifted effects=3
 ;   other outcomes: 0.104:{(r0 ?x ?y) (not (r3 ?x ?y))}, 0.029:{(r3 ?y ?x)}, 0.028:{(not (r3 ?x ?y))} ...
 (:action pick-place-g0-r1-leaf3
  :parameters ( ?x - block ?y - block)
  :precondition (and (not (= ?x ?y)) (not (r0 ?y ?x)) (not (r1 ?x ?x)) (r1 ?x ?y) (not (r1 ?y ?y)) (r3 ?x ?y))
  :effect (and (r0 ?x ?y) (not (r1 ?x ?y)) (not (r3 ?x ?y))(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (not (r0 ?y ?z)) (not (r1 ?z ?x)) (r3 ?x ?z) (not (r3 ?z ?x))) (r0 ?z ?y)))(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (not (r0 ?y ?z)) (not (r1 ?z ?x)) (r3 ?x ?z) (not (r3 ?z ?x))) (not (r3 ?z ?y))))(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (not (r0 ?z ?y)) (not (r1 ?x ?z)) (not (r3 ?x ?z)) (r3 ?y ?z)) (not (r0 ?x ?z))))(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (not (r0 ?z ?y)) (not (r1 ?x ?z)) (not (r3 ?x ?z)) (r3 ?y ?z)) (r1 ?x ?z)))(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (not (r0 ?z ?y)) (not (r1 ?x ?z)) (not (r3 ?x ?z)) (r3 ?y ?z)) (r3 ?x ?z)))(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (r0 ?x ?z) (not (r0 ?y ?z)) (r1 ?x ?z) (not (r3 ?x ?z))) (not (r0 ?x ?z))))(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (r0 ?x ?z) (not (r0 ?y ?z)) (r1 ?x ?z) (not (r3 ?x ?z))) (r3 ?x ?z)))))
 ; pick-place-g0-r1-leaf4: execute with g=0 r=1; stands for offsets (g=0,r=1) (g=0,r=-1)
 ;   support=426 p=0.5352 lifted effects=3
 ;   other outcomes: 0.394:{(not (r0 ?x ?y)) (r1 ?x ?x) (r1 ?x ?y) (r3 ?x ?y)}, 0.049:{-}, 0.012:{(not (r0 ?x ?y)) (r1 ?x ?y) (r3 ?x ?y)} ...
 (:action pick-place-g0-r1-leaf4
  :parameters ( ?x - block ?y - block)
  :precondition (and (not (= ?x ?y)) (r0 ?x ?y) (not (r1 ?x ?x)) (not (r1 ?x ?y)) (r1 ?y ?y))
  :effect (and (r1 ?x ?y)(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (not (r0 ?y ?z)) (not (r1 ?z ?x)) (r3 ?x ?z) (not (r3 ?z ?x))) (r0 ?z ?y)))(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (not (r0 ?y ?z)) (not (r1 ?z ?x)) (r3 ?x ?z) (not (r3 ?z ?x))) (not (r3 ?z ?y))))(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (not (r0 ?z ?y)) (not (r1 ?x ?z)) (not (r3 ?x ?z)) (r3 ?y ?z)) (not (r0 ?x ?z))))(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (not (r0 ?z ?y)) (not (r1 ?x ?z)) (not (r3 ?x ?z)) (r3 ?y ?z)) (r1 ?x ?z)))(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (not (r0 ?z ?y)) (not (r1 ?x ?z)) (not (r3 ?x ?z)) (r3 ?y ?z)) (r3 ?x ?z)))(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (r0 ?x ?z) (not (r0 ?y ?z)) (r1 ?x ?z) (not (r3 ?x ?z))) (not (r0 ?x ?z))))(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (r0 ?x ?z) (not (r0 ?y ?z)) (r1 ?x ?z) (not (r3 ?x ?z))) (r3 ?x ?z)))))
 ; pick-place-g1-rm1-leaf1: execute with g=1 r=-1; stands for offsets (g=1,r=-1)
 ;   support=624 p=0.7708 lifted effects=0
 ;   other outcomes: 0.062:{-}, 0.054:{(r0 ?x ?y) (not (r1 ?x ?y)) (not (r3 ?x ?y))}, 0.054:{-} ...
 (:action pick-place-g1-rm1-leaf1
  :parameters ( ?x - block ?y - block)
  :precondition (and (not (= ?x ?y)) (b0 ?x) (b0 ?y) (r3 ?x ?y) (r3 ?y ?x))
  :effect (and (r0 ?x ?y) (not (r3 ?x ?y))))
 ; pick-place-g1-rm1-leaf2: execute with g=1 r=-1; stands for offsets (g=1,r=-1)
 ;   support=456 p=0.7215 lifted effects=0
 ;   other outcomes: 0.105:{-}, 0.061:{(r0 ?x ?y)}, 0.055:{-} ...
 (:action pick-place-g1-rm1-leaf2
  :parameters ( ?x - block ?y - block)
  :precondition (and (not (= ?x ?y)) (b0 ?x) (r1 ?x ?y) (not (r3 ?x ?y)))
  :effect (and (not (r0 ?x ?y)) (r3 ?x ?y)))
 ; pick-place-g1-rm1-leaf3: execute with g=1 r=-1; stands for offsets (g=1,r=-1)
 ;   support=452 p=0.6018 lifted effects=0
 ;   other outcomes: 0.319:{(not (r0 ?x ?y)) (r1 ?x ?y) (r3 ?x ?y)}, 0.033:{-}, 0.022:{(r1 ?x ?y) (r3 ?x ?y)} ...
 (:action pick-place-g1-rm1-leaf3
  :parameters ( ?x - block ?y - block)
  :precondition (and (not (= ?x ?y)) (b0 ?x) (not (r1 ?x ?y)) (not (r3 ?x ?y)))
  :effect (and (r1 ?x ?y)))
 ; pick-place-g1-r1-leaf1: execute with g=1 r=1; stands for offsets (g=1,r=1) (g=-1,r=-1)
 ;   support=2733 p=0.7790 lifted effects=3
 ;   other outcomes: 0.096:{(r0 ?x ?y) (not (r3 ?x ?y))}, 0.038:{-}, 0.028:{-} ...
 (:action pick-place-g1-r1-leaf1
  :parameters ( ?x - block ?y - block)
  :precondition (and (not (= ?x ?y)) (b0 ?x) (not (r0 ?x ?y)) (r3 ?y ?x) (not (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r0 ?z ?y)))))
  :effect (and (r0 ?x ?y) (not (r1 ?x ?y)) (not (r3 ?x ?y))(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (not (r0 ?z ?y)) (not (r1 ?x ?z)) (not (r3 ?x ?z)) (r3 ?y ?z)) (not (r0 ?x ?z))))(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (not (r0 ?z ?y)) (not (r1 ?x ?z)) (not (r3 ?x ?z)) (r3 ?y ?z)) (r1 ?x ?z)))(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (not (r0 ?z ?y)) (not (r1 ?x ?z)) (not (r3 ?x ?z)) (r3 ?y ?z)) (r3 ?x ?z)))(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (r3 ?x ?z) (r3 ?y ?z) (r3 ?z ?x) (not (r3 ?z ?y))) (r0 ?x ?z)))(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (r3 ?x ?z) (r3 ?y ?z) (r3 ?z ?x) (not (r3 ?z ?y))) (not (r1 ?x ?z))))(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (r3 ?x ?z) (r3 ?y ?z) (r3 ?z ?x) (not (r3 ?z ?y))) (not (r3 ?x ?z))))(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (r3 ?x ?z) (not (r3 ?y ?z)) (r3 ?z ?x)) (r0 ?x ?z)))(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (r3 ?x ?z) (not (r3 ?y ?z)) (r3 ?z ?x)) (not (r3 ?x ?z))))))
 ; pick-place-g1-r1-leaf2: execute with g=1 r=1; stands for offsets (g=1,r=1) (g=-1,r=-1)
 ;   support=334 p=0.6886 lifted effects=2
 ;   other outcomes: 0.096:{(r0 ?x ?y) (not (r1 ?x ?y)) (not (r3 ?x ?y))}, 0.060:{-}, 0.033:{(not (r3 ?x ?y))} ...
 (:action pick-place-g1-r1-leaf2
  :parameters ( ?x - block ?y - block)
  :precondition (and (not (= ?x ?y)) (b0 ?x) (not (r0 ?x ?y)) (r3 ?y ?x) (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r0 ?z ?y))))
  :effect (and (r0 ?x ?y) (not (r3 ?x ?y))(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (not (r0 ?z ?y)) (not (r1 ?x ?z)) (not (r3 ?x ?z)) (r3 ?y ?z)) (not (r0 ?x ?z))))(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (not (r0 ?z ?y)) (not (r1 ?x ?z)) (not (r3 ?x ?z)) (r3 ?y ?z)) (r1 ?x ?z)))(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (not (r0 ?z ?y)) (not (r1 ?x ?z)) (not (r3 ?x ?z)) (r3 ?y ?z)) (r3 ?x ?z)))(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (r3 ?x ?z) (r3 ?y ?z) (r3 ?z ?x) (not (r3 ?z ?y))) (r0 ?x ?z)))(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (r3 ?x ?z) (r3 ?y ?z) (r3 ?z ?x) (not (r3 ?z ?y))) (not (r1 ?x ?z))))(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (r3 ?x ?z) (r3 ?y ?z) (r3 ?z ?x) (not (r3 ?z ?y))) (not (r3 ?x ?z))))))
 ; pick-place-g1-r0-leaf1: execute with g=1 r=0; stands for offsets (g=1,r=0) (g=-1,r=0)
 ;   support=1655 p=0.8308 lifted effects=1
 ;   other outcomes: 0.053:{-}, 0.050:{(r0 ?x ?y) (not (r1 ?x ?y)) (not (r3 ?x ?y))}, 0.041:{-} ...
 (:action pick-place-g1-r0-leaf1
  :parameters ( ?x - block ?y - block)
  :precondition (and (not (= ?x ?y)) (b0 ?x) (r1 ?y ?y) (r3 ?x ?y))
  :effect (and (r0 ?x ?y) (not (r3 ?x ?y))(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (not (r0 ?y ?z)) (not (r0 ?z ?y)) (not (r1 ?x ?z)) (r1 ?y ?z) (not (r3 ?x ?z))) (not (r0 ?x ?z))))(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (not (r0 ?y ?z)) (not (r0 ?z ?y)) (not (r1 ?x ?z)) (r1 ?y ?z) (not (r3 ?x ?z))) (r1 ?x ?z)))(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (not (r0 ?y ?z)) (not (r0 ?z ?y)) (not (r1 ?x ?z)) (r1 ?y ?z) (not (r3 ?x ?z))) (r3 ?x ?z)))))
 ; pick-place-g1-r0-leaf2: execute with g=1 r=0; stands for offsets (g=1,r=0) (g=-1,r=0)
 ;   support=1295 p=0.7429 lifted effects=1
 ;   other outcomes: 0.123:{(r0 ?x ?y) (not (r3 ?x ?y))}, 0.038:{-}, 0.036:{-} ...
 (:action pick-place-g1-r0-leaf2
  :parameters ( ?x - block ?y - block)
  :precondition (and (not (= ?x ?y)) (b0 ?x) (not (r1 ?y ?y)) (r3 ?x ?y) (r3 ?y ?x))
  :effect (and (r0 ?x ?y) (not (r1 ?x ?y)) (not (r3 ?x ?y))(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (not (r0 ?y ?z)) (not (r0 ?z ?y)) (not (r1 ?x ?z)) (r1 ?y ?z) (not (r3 ?x ?z))) (not (r0 ?x ?z))))(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (not (r0 ?y ?z)) (not (r0 ?z ?y)) (not (r1 ?x ?z)) (r1 ?y ?z) (not (r3 ?x ?z))) (r1 ?x ?z)))(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (not (r0 ?y ?z)) (not (r0 ?z ?y)) (not (r1 ?x ?z)) (r1 ?y ?z) (not (r3 ?x ?z))) (r3 ?x ?z)))))
 ; pick-place-g1-r0-leaf3: execute with g=1 r=0; stands for offsets (g=1,r=0) (g=-1,r=0)
 ;   support=258 p=0.8760 lifted effects=1
 ;   other outcomes: 0.109:{-}, 0.016:{-}
 (:action pick-place-g1-r0-leaf3
  :parameters ( ?x - block ?y - block)
  :precondition (and (not (= ?x ?y)) (b0 ?x) (not (r1 ?x ?y)) (r1 ?y ?y) (not (r3 ?x ?y)))
  :effect (and (r1 ?x ?y)(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (not (r0 ?y ?z)) (not (r0 ?z ?y)) (not (r1 ?x ?z)) (r1 ?y ?z) (not (r3 ?x ?z))) (not (r0 ?x ?z))))(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (not (r0 ?y ?z)) (not (r0 ?z ?y)) (not (r1 ?x ?z)) (r1 ?y ?z) (not (r3 ?x ?z))) (r1 ?x ?z)))(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (not (r0 ?y ?z)) (not (r0 ?z ?y)) (not (r1 ?x ?z)) (r1 ?y ?z) (not (r3 ?x ?z))) (r3 ?x ?z)))))
 ; pick-place-g0-r0-leaf1: execute with g=0 r=0; stands for offsets (g=0,r=0)
 ;   support=1820 p=0.8973 lifted effects=1
 ;   other outcomes: 0.053:{-}, 0.019:{(not (r1 ?x ?x))}, 0.012:{-} ...
 (:action pick-place-g0-r0-leaf1
  :parameters ( ?x - block ?y - block)
  :precondition (and (not (= ?x ?y)) (not (r0 ?y ?x)) (r1 ?x ?x) (not (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r0 ?z ?y)))))
  :effect (and (r0 ?x ?y) (not (r1 ?x ?x)) (not (r1 ?x ?y)) (not (r3 ?x ?y))(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (r0 ?y ?z) (not (r1 ?y ?z)) (r3 ?x ?z) (r3 ?z ?x)) (r0 ?x ?z)))(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (r0 ?y ?z) (not (r1 ?y ?z)) (r3 ?x ?z) (r3 ?z ?x)) (not (r3 ?x ?z))))))
 ; pick-place-g0-r0-leaf2: execute with g=0 r=0; stands for offsets (g=0,r=0)
 ;   support=1505 p=0.7455 lifted effects=1
 ;   other outcomes: 0.157:{(r0 ?x ?y) (not (r3 ?x ?y))}, 0.025:{-}, 0.022:{(r0 ?x ?y) (not (r1 ?x ?y))} ...
 (:action pick-place-g0-r0-leaf2
  :parameters ( ?x - block ?y - block)
  :precondition (and (not (= ?x ?y)) (not (r0 ?x ?y)) (not (r1 ?x ?x)) (r3 ?y ?x))
  :effect (and (r0 ?x ?y) (not (r1 ?x ?y)) (not (r3 ?x ?y))(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (r0 ?y ?z) (not (r1 ?y ?z)) (r3 ?x ?z) (r3 ?z ?x)) (r0 ?x ?z)))(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (r0 ?y ?z) (not (r1 ?y ?z)) (r3 ?x ?z) (r3 ?z ?x)) (not (r3 ?x ?z))))))
 ; pick-place-g0-r0-leaf3: execute with g=0 r=0; stands for offsets (g=0,r=0)
 ;   support=243 p=0.5679 lifted effects=1
 ;   other outcomes: 0.276:{(r0 ?x ?y) (not (r1 ?x ?x)) (not (r1 ?x ?y)) (not (r3 ?x ?y))}, 0.078:{-}, 0.045:{-} ...
 (:action pick-place-g0-r0-leaf3
  :parameters ( ?x - block ?y - block)
  :precondition (and (not (= ?x ?y)) (not (r0 ?y ?x)) (r1 ?x ?x) (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r0 ?z ?y))))
  :effect (and (r0 ?x ?y) (not (r1 ?x ?x)) (not (r3 ?x ?y))(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (r0 ?y ?z) (not (r1 ?y ?z)) (r3 ?x ?z) (r3 ?z ?x)) (r0 ?x ?z)))(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (r0 ?y ?z) (not (r1 ?y ?z)) (r3 ?x ?z) (r3 ?z ?x)) (not (r3 ?x ?z))))))
 ; pick-place-gm1-r1-leaf1: execute with g=-1 r=1; stands for offsets (g=-1,r=1)
 ;   support=639 p=0.6260 lifted effects=0
 ;   other outcomes: 0.106:{-}, 0.095:{-}, 0.042:{(r0 ?x ?y) (not (r1 ?x ?y)) (not (r3 ?x ?y))} ...
 (:action pick-place-gm1-r1-leaf1
  :parameters ( ?x - block ?y - block)
  :precondition (and (not (= ?x ?y)) (b0 ?x) (b0 ?y) (not (r0 ?x ?y)) (not (r0 ?y ?x)))
  :effect (and (not (r3 ?x ?y))))
 ; pick-place-gm1-r1-leaf2: execute with g=-1 r=1; stands for offsets (g=-1,r=1)
 ;   support=453 p=0.6049 lifted effects=0
 ;   other outcomes: 0.322:{(not (r0 ?x ?y)) (r1 ?x ?y) (r3 ?x ?y)}, 0.031:{-}, 0.031:{-} ...
 (:action pick-place-gm1-r1-leaf2
  :parameters ( ?x - block ?y - block)
  :precondition (and (not (= ?x ?y)) (b0 ?x) (r0 ?x ?y) (not (r1 ?x ?y)))
  :effect (and (not (r0 ?x ?y)) (r1 ?x ?y)))
 ; pick-place-gm1-r1-leaf3: execute with g=-1 r=1; stands for offsets (g=-1,r=1)
 ;   support=368 p=0.7908 lifted effects=0
 ;   other outcomes: 0.120:{(not (r0 ?x ?y))}, 0.030:{-}, 0.016:{(not (r0 ?x ?y)) (r1 ?x ?x) (r3 ?x ?y)} ...
 (:action pick-place-gm1-r1-leaf3
  :parameters ( ?x - block ?y - block)
  :precondition (and (not (= ?x ?y)) (b0 ?x) (r0 ?x ?y) (r1 ?x ?y))
  :effect (and (not (r0 ?x ?y)) (r3 ?x ?y)))
)
