; Probabilistic domain (PPDDL) learned by symbolic.operators from binarised Relational DeepSym symbols.
; 4 object-symbol bits, 4 relation heads, 21 operators.
; Predicates: (b<i> ?a) = object-symbol bit i of ?a is on;
;             (r<h> ?a ?b) = relation head h holds from ?a to ?b.
; Actions: pick ?x at grasp offset g, release on ?y at release offset r; the name
;   carries the offsets to execute (gm1 = -1); other offsets it stands for are listed.
;   support = training transitions in the tree leaf, p = share with exactly these effects.
(define (domain learned-prob)
 (:requirements :typing :negative-preconditions :equality :conditional-effects :existential-preconditions :universal-preconditions :probabilistic-effects)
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
 ; put-down-g1-leaf1: execute with g=1 r=2; stands for offsets (g=1,r=2) (g=-1,r=2)
 ;   support=1675 p=0.9815 lifted effects=3
 ;   other outcomes: 0.012:{-}, 0.005:{(r1 ?x ?x)}, 0.001:{(not (r1 ?x ?x))} ...
 (:action put-down-g1-leaf1
  :parameters (?x - block)
  :precondition (and (b0 ?x) (exists (?z - block) (and (not (= ?z ?x)) (r0 ?x ?z))))
  :effect (probabilistic
   0.981492 (and (forall (?z - block) (when (and (not (= ?z ?x)) (not (r1 ?x ?z)) (not (r3 ?x ?z))) (and (not (r0 ?x ?z)) (r1 ?x ?z) (r3 ?x ?z)))) (forall (?z - block) (when (and (not (= ?z ?x)) (r0 ?x ?z) (not (r0 ?z ?x)) (not (r1 ?x ?x)) (r1 ?x ?z) (not (r3 ?x ?z))) (and (not (r0 ?x ?z)) (r3 ?x ?z)))) (forall (?z - block ?w - block) (when (and (not (= ?z ?x)) (not (= ?w ?x)) (not (= ?w ?z)) (r0 ?z ?w) (r0 ?z ?x) (r1 ?z ?w) (not (r3 ?z ?w))) (and (not (r0 ?z ?w)) (r3 ?z ?w)))))
   0.004776 (and (r1 ?x ?x) (forall (?z - block) (when (and (not (= ?z ?x)) (not (r1 ?x ?z)) (not (r3 ?x ?z))) (and (not (r0 ?x ?z)) (r1 ?x ?z) (r3 ?x ?z)))) (forall (?z - block) (when (and (not (= ?z ?x)) (r0 ?x ?z) (not (r0 ?z ?x)) (not (r1 ?x ?x)) (r1 ?x ?z) (not (r3 ?x ?z))) (and (not (r0 ?x ?z)) (r3 ?x ?z)))) (forall (?z - block ?w - block) (when (and (not (= ?z ?x)) (not (= ?w ?x)) (not (= ?w ?z)) (r0 ?z ?w) (r0 ?z ?x) (r1 ?z ?w) (not (r3 ?z ?w))) (and (not (r0 ?z ?w)) (r3 ?z ?w)))))
   0.001194 (and (not (r1 ?x ?x)) (forall (?z - block) (when (and (not (= ?z ?x)) (not (r1 ?x ?z)) (not (r3 ?x ?z))) (and (not (r0 ?x ?z)) (r1 ?x ?z) (r3 ?x ?z)))) (forall (?z - block) (when (and (not (= ?z ?x)) (r0 ?x ?z) (not (r0 ?z ?x)) (not (r1 ?x ?x)) (r1 ?x ?z) (not (r3 ?x ?z))) (and (not (r0 ?x ?z)) (r3 ?x ?z)))) (forall (?z - block ?w - block) (when (and (not (= ?z ?x)) (not (= ?w ?x)) (not (= ?w ?z)) (r0 ?z ?w) (r0 ?z ?x) (r1 ?z ?w) (not (r3 ?z ?w))) (and (not (r0 ?z ?w)) (r3 ?z ?w)))))
   0.000597 (and (not (r0 ?x ?x)) (r1 ?x ?x) (forall (?z - block) (when (and (not (= ?z ?x)) (not (r1 ?x ?z)) (not (r3 ?x ?z))) (and (not (r0 ?x ?z)) (r1 ?x ?z) (r3 ?x ?z)))) (forall (?z - block) (when (and (not (= ?z ?x)) (r0 ?x ?z) (not (r0 ?z ?x)) (not (r1 ?x ?x)) (r1 ?x ?z) (not (r3 ?x ?z))) (and (not (r0 ?x ?z)) (r3 ?x ?z)))) (forall (?z - block ?w - block) (when (and (not (= ?z ?x)) (not (= ?w ?x)) (not (= ?w ?z)) (r0 ?z ?w) (r0 ?z ?x) (r1 ?z ?w) (not (r3 ?z ?w))) (and (not (r0 ?z ?w)) (r3 ?z ?w)))))
  ))
 ; pick-place-g0-r1-leaf1: execute with g=0 r=1; stands for offsets (g=0,r=1) (g=0,r=-1)
 ;   support=1191 p=0.7557 lifted effects=1
 ;   other outcomes: 0.098:{(r1 ?x ?x)}, 0.052:{-}, 0.050:{(r0 ?x ?y) (not (r1 ?x ?y)) (not (r3 ?x ?y))} ...
 (:action pick-place-g0-r1-leaf1
  :parameters (?x - block ?y - block)
  :precondition (and (not (= ?x ?y)) (not (r1 ?x ?x)) (r1 ?y ?y) (r3 ?x ?y))
  :effect (probabilistic
   0.755667 (and (r0 ?x ?y) (not (r3 ?x ?y)) (forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (not (r0 ?y ?z)) (not (r1 ?x ?z)) (r1 ?z ?y) (not (r3 ?x ?z)) (r3 ?y ?z)) (and (not (r0 ?x ?z)) (r1 ?x ?z) (r3 ?x ?z)))))
   0.098236 (and (r1 ?x ?x) (forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (not (r0 ?y ?z)) (not (r1 ?x ?z)) (r1 ?z ?y) (not (r3 ?x ?z)) (r3 ?y ?z)) (and (not (r0 ?x ?z)) (r1 ?x ?z) (r3 ?x ?z)))))
   0.052057 (and (forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (not (r0 ?y ?z)) (not (r1 ?x ?z)) (r1 ?z ?y) (not (r3 ?x ?z)) (r3 ?y ?z)) (and (not (r0 ?x ?z)) (r1 ?x ?z) (r3 ?x ?z)))))
   0.049538 (and (r0 ?x ?y) (not (r1 ?x ?y)) (not (r3 ?x ?y)) (forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (not (r0 ?y ?z)) (not (r1 ?x ?z)) (r1 ?z ?y) (not (r3 ?x ?z)) (r3 ?y ?z)) (and (not (r0 ?x ?z)) (r1 ?x ?z) (r3 ?x ?z)))))
   0.005877 (and (not (r3 ?x ?y)) (forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (not (r0 ?y ?z)) (not (r1 ?x ?z)) (r1 ?z ?y) (not (r3 ?x ?z)) (r3 ?y ?z)) (and (not (r0 ?x ?z)) (r1 ?x ?z) (r3 ?x ?z)))))
   0.004198 (and (r0 ?x ?y) (forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (not (r0 ?y ?z)) (not (r1 ?x ?z)) (r1 ?z ?y) (not (r3 ?x ?z)) (r3 ?y ?z)) (and (not (r0 ?x ?z)) (r1 ?x ?z) (r3 ?x ?z)))))
   0.001679 (and (r1 ?x ?x) (not (r3 ?x ?y)) (forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (not (r0 ?y ?z)) (not (r1 ?x ?z)) (r1 ?z ?y) (not (r3 ?x ?z)) (r3 ?y ?z)) (and (not (r0 ?x ?z)) (r1 ?x ?z) (r3 ?x ?z)))))
   0.000839 (and (r1 ?x ?x) (not (r3 ?y ?y)) (forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (not (r0 ?y ?z)) (not (r1 ?x ?z)) (r1 ?z ?y) (not (r3 ?x ?z)) (r3 ?y ?z)) (and (not (r0 ?x ?z)) (r1 ?x ?z) (r3 ?x ?z)))))
   0.000839 (and (not (r1 ?y ?y)) (forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (not (r0 ?y ?z)) (not (r1 ?x ?z)) (r1 ?z ?y) (not (r3 ?x ?z)) (r3 ?y ?z)) (and (not (r0 ?x ?z)) (r1 ?x ?z) (r3 ?x ?z)))))
   0.000839 (and (not (r3 ?y ?x)) (forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (not (r0 ?y ?z)) (not (r1 ?x ?z)) (r1 ?z ?y) (not (r3 ?x ?z)) (r3 ?y ?z)) (and (not (r0 ?x ?z)) (r1 ?x ?z) (r3 ?x ?z)))))
   0.000839 (and (not (r1 ?x ?y)) (not (r3 ?x ?y)) (forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (not (r0 ?y ?z)) (not (r1 ?x ?z)) (r1 ?z ?y) (not (r3 ?x ?z)) (r3 ?y ?z)) (and (not (r0 ?x ?z)) (r1 ?x ?z) (r3 ?x ?z)))))
   0.000839 (and (r1 ?x ?y) (not (r3 ?x ?y)) (forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (not (r0 ?y ?z)) (not (r1 ?x ?z)) (r1 ?z ?y) (not (r3 ?x ?z)) (r3 ?y ?z)) (and (not (r0 ?x ?z)) (r1 ?x ?z) (r3 ?x ?z)))))
   0.000839 (and (not (r0 ?x ?y)) (forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (not (r0 ?y ?z)) (not (r1 ?x ?z)) (r1 ?z ?y) (not (r3 ?x ?z)) (r3 ?y ?z)) (and (not (r0 ?x ?z)) (r1 ?x ?z) (r3 ?x ?z)))))
   0.000839 (and (not (r0 ?x ?x)) (r1 ?x ?x) (forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (not (r0 ?y ?z)) (not (r1 ?x ?z)) (r1 ?z ?y) (not (r3 ?x ?z)) (r3 ?y ?z)) (and (not (r0 ?x ?z)) (r1 ?x ?z) (r3 ?x ?z)))))
   0.000839 (and (r0 ?x ?y) (r1 ?x ?x) (forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (not (r0 ?y ?z)) (not (r1 ?x ?z)) (r1 ?z ?y) (not (r3 ?x ?z)) (r3 ?y ?z)) (and (not (r0 ?x ?z)) (r1 ?x ?z) (r3 ?x ?z)))))
  ))
 ; pick-place-g0-r1-leaf2: execute with g=0 r=1; stands for offsets (g=0,r=1) (g=0,r=-1)
 ;   support=1151 p=0.7368 lifted effects=1
 ;   other outcomes: 0.109:{-}, 0.059:{-}, 0.047:{(r0 ?x ?y) (not (r1 ?x ?x)) (not (r3 ?x ?y))} ...
 (:action pick-place-g0-r1-leaf2
  :parameters (?x - block ?y - block)
  :precondition (and (not (= ?x ?y)) (b0 ?y) (r1 ?x ?x) (r3 ?y ?x))
  :effect (probabilistic
   0.736750 (and (r0 ?x ?y) (not (r1 ?x ?x)) (not (r1 ?x ?y)) (not (r3 ?x ?y)) (forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (not (r0 ?y ?z)) (not (r1 ?x ?z)) (r1 ?z ?y) (not (r3 ?x ?z)) (r3 ?y ?z)) (and (not (r0 ?x ?z)) (r1 ?x ?z) (r3 ?x ?z)))))
   0.059079 (and (forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (not (r0 ?y ?z)) (not (r1 ?x ?z)) (r1 ?z ?y) (not (r3 ?x ?z)) (r3 ?y ?z)) (and (not (r0 ?x ?z)) (r1 ?x ?z) (r3 ?x ?z)))))
   0.046915 (and (r0 ?x ?y) (not (r1 ?x ?x)) (not (r3 ?x ?y)) (forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (not (r0 ?y ?z)) (not (r1 ?x ?z)) (r1 ?z ?y) (not (r3 ?x ?z)) (r3 ?y ?z)) (and (not (r0 ?x ?z)) (r1 ?x ?z) (r3 ?x ?z)))))
   0.011294 (and (r0 ?x ?y) (not (r3 ?x ?y)) (forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (not (r0 ?y ?z)) (not (r1 ?x ?z)) (r1 ?z ?y) (not (r3 ?x ?z)) (r3 ?y ?z)) (and (not (r0 ?x ?z)) (r1 ?x ?z) (r3 ?x ?z)))))
   0.011294 (and (r1 ?y ?y) (forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (not (r0 ?y ?z)) (not (r1 ?x ?z)) (r1 ?z ?y) (not (r3 ?x ?z)) (r3 ?y ?z)) (and (not (r0 ?x ?z)) (r1 ?x ?z) (r3 ?x ?z)))))
   0.009556 (and (not (r1 ?x ?x)) (forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (not (r0 ?y ?z)) (not (r1 ?x ?z)) (r1 ?z ?y) (not (r3 ?x ?z)) (r3 ?y ?z)) (and (not (r0 ?x ?z)) (r1 ?x ?z) (r3 ?x ?z)))))
   0.002606 (and (not (r0 ?y ?x)) (forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (not (r0 ?y ?z)) (not (r1 ?x ?z)) (r1 ?z ?y) (not (r3 ?x ?z)) (r3 ?y ?z)) (and (not (r0 ?x ?z)) (r1 ?x ?z) (r3 ?x ?z)))))
   0.002606 (and (not (r3 ?x ?y)) (forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (not (r0 ?y ?z)) (not (r1 ?x ?z)) (r1 ?z ?y) (not (r3 ?x ?z)) (r3 ?y ?z)) (and (not (r0 ?x ?z)) (r1 ?x ?z) (r3 ?x ?z)))))
   0.001737 (and (not (r1 ?x ?x)) (not (r1 ?x ?y)) (forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (not (r0 ?y ?z)) (not (r1 ?x ?z)) (r1 ?z ?y) (not (r3 ?x ?z)) (r3 ?y ?z)) (and (not (r0 ?x ?z)) (r1 ?x ?z) (r3 ?x ?z)))))
   0.000868 (and (r0 ?x ?y) (not (r0 ?y ?x)) (not (r1 ?x ?x)) (not (r1 ?x ?y)) (not (r3 ?x ?y)) (forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (not (r0 ?y ?z)) (not (r1 ?x ?z)) (r1 ?z ?y) (not (r3 ?x ?z)) (r3 ?y ?z)) (and (not (r0 ?x ?z)) (r1 ?x ?z) (r3 ?x ?z)))))
   0.000868 (and (r0 ?x ?y) (not (r1 ?x ?x)) (not (r1 ?x ?y)) (forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (not (r0 ?y ?z)) (not (r1 ?x ?z)) (r1 ?z ?y) (not (r3 ?x ?z)) (r3 ?y ?z)) (and (not (r0 ?x ?z)) (r1 ?x ?z) (r3 ?x ?z)))))
   0.000868 (and (r0 ?x ?y) (not (r1 ?x ?x)) (forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (not (r0 ?y ?z)) (not (r1 ?x ?z)) (r1 ?z ?y) (not (r3 ?x ?z)) (r3 ?y ?z)) (and (not (r0 ?x ?z)) (r1 ?x ?z) (r3 ?x ?z)))))
   0.000868 (and (r0 ?x ?y) (not (r1 ?x ?y)) (not (r3 ?x ?y)) (forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (not (r0 ?y ?z)) (not (r1 ?x ?z)) (r1 ?z ?y) (not (r3 ?x ?z)) (r3 ?y ?z)) (and (not (r0 ?x ?z)) (r1 ?x ?z) (r3 ?x ?z)))))
   0.000868 (and (r0 ?x ?y) (forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (not (r0 ?y ?z)) (not (r1 ?x ?z)) (r1 ?z ?y) (not (r3 ?x ?z)) (r3 ?y ?z)) (and (not (r0 ?x ?z)) (r1 ?x ?z) (r3 ?x ?z)))))
   0.000868 (and (r0 ?x ?x) (forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (not (r0 ?y ?z)) (not (r1 ?x ?z)) (r1 ?z ?y) (not (r3 ?x ?z)) (r3 ?y ?z)) (and (not (r0 ?x ?z)) (r1 ?x ?z) (r3 ?x ?z)))))
   0.000868 (and (r0 ?x ?y) (r0 ?y ?y) (not (r1 ?x ?x)) (not (r1 ?x ?y)) (not (r3 ?x ?y)) (forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (not (r0 ?y ?z)) (not (r1 ?x ?z)) (r1 ?z ?y) (not (r3 ?x ?z)) (r3 ?y ?z)) (and (not (r0 ?x ?z)) (r1 ?x ?z) (r3 ?x ?z)))))
   0.000868 (and (not (r1 ?x ?x)) (r1 ?y ?y) (forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (not (r0 ?y ?z)) (not (r1 ?x ?z)) (r1 ?z ?y) (not (r3 ?x ?z)) (r3 ?y ?z)) (and (not (r0 ?x ?z)) (r1 ?x ?z) (r3 ?x ?z)))))
   0.000868 (and (not (r0 ?x ?x)) (r1 ?y ?y) (forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (not (r0 ?y ?z)) (not (r1 ?x ?z)) (r1 ?z ?y) (not (r3 ?x ?z)) (r3 ?y ?z)) (and (not (r0 ?x ?z)) (r1 ?x ?z) (r3 ?x ?z)))))
   0.000868 (and (not (r0 ?y ?x)) (r1 ?y ?y) (forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (not (r0 ?y ?z)) (not (r1 ?x ?z)) (r1 ?z ?y) (not (r3 ?x ?z)) (r3 ?y ?z)) (and (not (r0 ?x ?z)) (r1 ?x ?z) (r3 ?x ?z)))))
  ))
 ; pick-place-g0-r1-leaf3: execute with g=0 r=1; stands for offsets (g=0,r=1) (g=0,r=-1)
 ;   support=1089 p=0.7649 lifted effects=1
 ;   other outcomes: 0.074:{(r0 ?x ?y) (not (r3 ?x ?y))}, 0.032:{-}, 0.030:{-} ...
 (:action pick-place-g0-r1-leaf3
  :parameters (?x - block ?y - block)
  :precondition (and (not (= ?x ?y)) (not (r1 ?x ?x)) (r1 ?x ?y) (not (r1 ?y ?y)) (r3 ?y ?x) (not (exists (?z - block) (and (not (= ?z ?x)) (not (= ?z ?y)) (r0 ?z ?y)))))
  :effect (probabilistic
   0.764921 (and (r0 ?x ?y) (not (r1 ?x ?y)) (not (r3 ?x ?y)) (forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (not (r0 ?y ?z)) (not (r1 ?x ?z)) (r1 ?z ?y) (not (r3 ?x ?z)) (r3 ?y ?z)) (and (not (r0 ?x ?z)) (r1 ?x ?z) (r3 ?x ?z)))))
   0.074380 (and (r0 ?x ?y) (not (r3 ?x ?y)) (forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (not (r0 ?y ?z)) (not (r1 ?x ?z)) (r1 ?z ?y) (not (r3 ?x ?z)) (r3 ?y ?z)) (and (not (r0 ?x ?z)) (r1 ?x ?z) (r3 ?x ?z)))))
   0.030303 (and (forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (not (r0 ?y ?z)) (not (r1 ?x ?z)) (r1 ?z ?y) (not (r3 ?x ?z)) (r3 ?y ?z)) (and (not (r0 ?x ?z)) (r1 ?x ?z) (r3 ?x ?z)))))
   0.024793 (and (not (r1 ?x ?y)) (forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (not (r0 ?y ?z)) (not (r1 ?x ?z)) (r1 ?z ?y) (not (r3 ?x ?z)) (r3 ?y ?z)) (and (not (r0 ?x ?z)) (r1 ?x ?z) (r3 ?x ?z)))))
   0.023875 (and (r0 ?x ?y) (not (r1 ?x ?y)) (forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (not (r0 ?y ?z)) (not (r1 ?x ?z)) (r1 ?z ?y) (not (r3 ?x ?z)) (r3 ?y ?z)) (and (not (r0 ?x ?z)) (r1 ?x ?z) (r3 ?x ?z)))))
   0.021120 (and (r1 ?x ?x) (forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (not (r0 ?y ?z)) (not (r1 ?x ?z)) (r1 ?z ?y) (not (r3 ?x ?z)) (r3 ?y ?z)) (and (not (r0 ?x ?z)) (r1 ?x ?z) (r3 ?x ?z)))))
   0.004591 (and (not (r3 ?x ?y)) (forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (not (r0 ?y ?z)) (not (r1 ?x ?z)) (r1 ?z ?y) (not (r3 ?x ?z)) (r3 ?y ?z)) (and (not (r0 ?x ?z)) (r1 ?x ?z) (r3 ?x ?z)))))
   0.003673 (and (r0 ?x ?y) (not (r3 ?x ?y)) (not (r3 ?y ?x)) (forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (not (r0 ?y ?z)) (not (r1 ?x ?z)) (r1 ?z ?y) (not (r3 ?x ?z)) (r3 ?y ?z)) (and (not (r0 ?x ?z)) (r1 ?x ?z) (r3 ?x ?z)))))
   0.002754 (and (not (r1 ?x ?y)) (not (r3 ?x ?y)) (forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (not (r0 ?y ?z)) (not (r1 ?x ?z)) (r1 ?z ?y) (not (r3 ?x ?z)) (r3 ?y ?z)) (and (not (r0 ?x ?z)) (r1 ?x ?z) (r3 ?x ?z)))))
   0.002754 (and (r0 ?x ?y) (forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (not (r0 ?y ?z)) (not (r1 ?x ?z)) (r1 ?z ?y) (not (r3 ?x ?z)) (r3 ?y ?z)) (and (not (r0 ?x ?z)) (r1 ?x ?z) (r3 ?x ?z)))))
   0.002754 (and (not (r0 ?x ?y)) (r3 ?x ?y) (forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (not (r0 ?y ?z)) (not (r1 ?x ?z)) (r1 ?z ?y) (not (r3 ?x ?z)) (r3 ?y ?z)) (and (not (r0 ?x ?z)) (r1 ?x ?z) (r3 ?x ?z)))))
   0.002754 (and (r1 ?x ?x) (r1 ?y ?y) (forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (not (r0 ?y ?z)) (not (r1 ?x ?z)) (r1 ?z ?y) (not (r3 ?x ?z)) (r3 ?y ?z)) (and (not (r0 ?x ?z)) (r1 ?x ?z) (r3 ?x ?z)))))
   0.001836 (and (r0 ?x ?y) (not (r0 ?y ?x)) (not (r3 ?x ?y)) (forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (not (r0 ?y ?z)) (not (r1 ?x ?z)) (r1 ?z ?y) (not (r3 ?x ?z)) (r3 ?y ?z)) (and (not (r0 ?x ?z)) (r1 ?x ?z) (r3 ?x ?z)))))
   0.001836 (and (not (r0 ?x ?y)) (r1 ?x ?x) (r3 ?x ?y) (forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (not (r0 ?y ?z)) (not (r1 ?x ?z)) (r1 ?z ?y) (not (r3 ?x ?z)) (r3 ?y ?z)) (and (not (r0 ?x ?z)) (r1 ?x ?z) (r3 ?x ?z)))))
   0.000918 (and (not (r3 ?y ?x)) (forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (not (r0 ?y ?z)) (not (r1 ?x ?z)) (r1 ?z ?y) (not (r3 ?x ?z)) (r3 ?y ?z)) (and (not (r0 ?x ?z)) (r1 ?x ?z) (r3 ?x ?z)))))
   0.000918 (and (r0 ?x ?y) (r0 ?y ?x) (not (r3 ?x ?y)) (not (r3 ?y ?x)) (forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (not (r0 ?y ?z)) (not (r1 ?x ?z)) (r1 ?z ?y) (not (r3 ?x ?z)) (r3 ?y ?z)) (and (not (r0 ?x ?z)) (r1 ?x ?z) (r3 ?x ?z)))))
   0.000918 (and (r0 ?x ?y) (not (r0 ?y ?x)) (not (r1 ?x ?y)) (not (r3 ?x ?y)) (forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (not (r0 ?y ?z)) (not (r1 ?x ?z)) (r1 ?z ?y) (not (r3 ?x ?z)) (r3 ?y ?z)) (and (not (r0 ?x ?z)) (r1 ?x ?z) (r3 ?x ?z)))))
   0.000918 (and (not (r0 ?x ?x)) (r1 ?x ?x) (forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (not (r0 ?y ?z)) (not (r1 ?x ?z)) (r1 ?z ?y) (not (r3 ?x ?z)) (r3 ?y ?z)) (and (not (r0 ?x ?z)) (r1 ?x ?z) (r3 ?x ?z)))))
   0.000918 (and (r0 ?x ?y) (r1 ?x ?x) (forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (not (r0 ?y ?z)) (not (r1 ?x ?z)) (r1 ?z ?y) (not (r3 ?x ?z)) (r3 ?y ?z)) (and (not (r0 ?x ?z)) (r1 ?x ?z) (r3 ?x ?z)))))
   0.000918 (and (r1 ?y ?y) (forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (not (r0 ?y ?z)) (not (r1 ?x ?z)) (r1 ?z ?y) (not (r3 ?x ?z)) (r3 ?y ?z)) (and (not (r0 ?x ?z)) (r1 ?x ?z) (r3 ?x ?z)))))
  ))
 ; pick-place-g0-r1-leaf4: execute with g=0 r=1; stands for offsets (g=0,r=1) (g=0,r=-1)
 ;   support=273 p=0.7729 lifted effects=1
 ;   other outcomes: 0.158:{(not (r0 ?x ?y)) (r1 ?x ?x) (r3 ?x ?y)}, 0.051:{(not (r0 ?x ?y)) (r1 ?x ?y) (r3 ?x ?y)}, 0.004:{-} ...
 (:action pick-place-g0-r1-leaf4
  :parameters (?x - block ?y - block)
  :precondition (and (not (= ?x ?y)) (not (b0 ?x)) (not (r1 ?x ?x)) (r1 ?y ?y) (not (r3 ?x ?y)))
  :effect (probabilistic
   0.772893 (and (not (r0 ?x ?y)) (r1 ?x ?x) (r1 ?x ?y) (r3 ?x ?y) (forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (not (r0 ?y ?z)) (not (r1 ?x ?z)) (r1 ?z ?y) (not (r3 ?x ?z)) (r3 ?y ?z)) (and (not (r0 ?x ?z)) (r1 ?x ?z) (r3 ?x ?z)))))
   0.157509 (and (not (r0 ?x ?y)) (r1 ?x ?x) (r3 ?x ?y) (forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (not (r0 ?y ?z)) (not (r1 ?x ?z)) (r1 ?z ?y) (not (r3 ?x ?z)) (r3 ?y ?z)) (and (not (r0 ?x ?z)) (r1 ?x ?z) (r3 ?x ?z)))))
   0.051282 (and (not (r0 ?x ?y)) (r1 ?x ?y) (r3 ?x ?y) (forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (not (r0 ?y ?z)) (not (r1 ?x ?z)) (r1 ?z ?y) (not (r3 ?x ?z)) (r3 ?y ?z)) (and (not (r0 ?x ?z)) (r1 ?x ?z) (r3 ?x ?z)))))
   0.003663 (and (r1 ?x ?y) (forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (not (r0 ?y ?z)) (not (r1 ?x ?z)) (r1 ?z ?y) (not (r3 ?x ?z)) (r3 ?y ?z)) (and (not (r0 ?x ?z)) (r1 ?x ?z) (r3 ?x ?z)))))
   0.003663 (and (not (r0 ?x ?y)) (r3 ?x ?y) (forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (not (r0 ?y ?z)) (not (r1 ?x ?z)) (r1 ?z ?y) (not (r3 ?x ?z)) (r3 ?y ?z)) (and (not (r0 ?x ?z)) (r1 ?x ?z) (r3 ?x ?z)))))
   0.003663 (and (r1 ?x ?x) (r3 ?x ?y) (forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (not (r0 ?y ?z)) (not (r1 ?x ?z)) (r1 ?z ?y) (not (r3 ?x ?z)) (r3 ?y ?z)) (and (not (r0 ?x ?z)) (r1 ?x ?z) (r3 ?x ?z)))))
   0.003663 (and (forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (not (r0 ?y ?z)) (not (r1 ?x ?z)) (r1 ?z ?y) (not (r3 ?x ?z)) (r3 ?y ?z)) (and (not (r0 ?x ?z)) (r1 ?x ?z) (r3 ?x ?z)))))
  ))
 ; pick-place-g0-r1-leaf5: execute with g=0 r=1; stands for offsets (g=0,r=1) (g=0,r=-1)
 ;   support=211 p=0.9336 lifted effects=1
 ;   other outcomes: 0.066:{-}
 (:action pick-place-g0-r1-leaf5
  :parameters (?x - block ?y - block)
  :precondition (and (not (= ?x ?y)) (b0 ?x) (not (r1 ?x ?x)) (not (r1 ?x ?y)) (r1 ?y ?y) (not (r3 ?x ?y)))
  :effect (probabilistic
   0.933649 (and (r1 ?x ?y) (forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (not (r0 ?y ?z)) (not (r1 ?x ?z)) (r1 ?z ?y) (not (r3 ?x ?z)) (r3 ?y ?z)) (and (not (r0 ?x ?z)) (r1 ?x ?z) (r3 ?x ?z)))))
  ))
 ; pick-place-g0-r0-leaf1: execute with g=0 r=0; stands for offsets (g=0,r=0)
 ;   support=1383 p=0.8113 lifted effects=1
 ;   other outcomes: 0.074:{(r0 ?x ?y) (not (r1 ?x ?x)) (not (r3 ?x ?y))}, 0.061:{-}, 0.019:{-} ...
 (:action pick-place-g0-r0-leaf1
  :parameters (?x - block ?y - block)
  :precondition (and (not (= ?x ?y)) (r1 ?x ?x) (r3 ?y ?x))
  :effect (probabilistic
   0.811279 (and (r0 ?x ?y) (not (r1 ?x ?x)) (not (r1 ?x ?y)) (not (r3 ?x ?y)) (forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (r0 ?y ?z) (not (r1 ?y ?z)) (r3 ?x ?z) (r3 ?z ?x)) (and (r0 ?x ?z) (not (r3 ?x ?z))))))
   0.074475 (and (r0 ?x ?y) (not (r1 ?x ?x)) (not (r3 ?x ?y)) (forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (r0 ?y ?z) (not (r1 ?y ?z)) (r3 ?x ?z) (r3 ?z ?x)) (and (r0 ?x ?z) (not (r3 ?x ?z))))))
   0.018799 (and (forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (r0 ?y ?z) (not (r1 ?y ?z)) (r3 ?x ?z) (r3 ?z ?x)) (and (r0 ?x ?z) (not (r3 ?x ?z))))))
   0.014461 (and (not (r1 ?x ?x)) (forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (r0 ?y ?z) (not (r1 ?y ?z)) (r3 ?x ?z) (r3 ?z ?x)) (and (r0 ?x ?z) (not (r3 ?x ?z))))))
   0.007230 (and (r0 ?x ?y) (not (r3 ?x ?y)) (forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (r0 ?y ?z) (not (r1 ?y ?z)) (r3 ?x ?z) (r3 ?z ?x)) (and (r0 ?x ?z) (not (r3 ?x ?z))))))
   0.003615 (and (not (r3 ?x ?y)) (forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (r0 ?y ?z) (not (r1 ?y ?z)) (r3 ?x ?z) (r3 ?z ?x)) (and (r0 ?x ?z) (not (r3 ?x ?z))))))
   0.002169 (and (not (r1 ?x ?x)) (not (r3 ?x ?y)) (forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (r0 ?y ?z) (not (r1 ?y ?z)) (r3 ?x ?z) (r3 ?z ?x)) (and (r0 ?x ?z) (not (r3 ?x ?z))))))
   0.001446 (and (r0 ?x ?y) (r0 ?y ?x) (not (r3 ?x ?y)) (not (r3 ?y ?x)) (forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (r0 ?y ?z) (not (r1 ?y ?z)) (r3 ?x ?z) (r3 ?z ?x)) (and (r0 ?x ?z) (not (r3 ?x ?z))))))
   0.001446 (and (r0 ?x ?x) (forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (r0 ?y ?z) (not (r1 ?y ?z)) (r3 ?x ?z) (r3 ?z ?x)) (and (r0 ?x ?z) (not (r3 ?x ?z))))))
   0.000723 (and (not (r1 ?y ?y)) (forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (r0 ?y ?z) (not (r1 ?y ?z)) (r3 ?x ?z) (r3 ?z ?x)) (and (r0 ?x ?z) (not (r3 ?x ?z))))))
   0.000723 (and (not (r0 ?y ?x)) (forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (r0 ?y ?z) (not (r1 ?y ?z)) (r3 ?x ?z) (r3 ?z ?x)) (and (r0 ?x ?z) (not (r3 ?x ?z))))))
   0.000723 (and (r0 ?x ?y) (forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (r0 ?y ?z) (not (r1 ?y ?z)) (r3 ?x ?z) (r3 ?z ?x)) (and (r0 ?x ?z) (not (r3 ?x ?z))))))
   0.000723 (and (not (r0 ?y ?x)) (not (r1 ?x ?x)) (r1 ?y ?y) (forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (r0 ?y ?z) (not (r1 ?y ?z)) (r3 ?x ?z) (r3 ?z ?x)) (and (r0 ?x ?z) (not (r3 ?x ?z))))))
   0.000723 (and (r0 ?y ?x) (r1 ?y ?y) (not (r3 ?y ?x)) (forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (r0 ?y ?z) (not (r1 ?y ?z)) (r3 ?x ?z) (r3 ?z ?x)) (and (r0 ?x ?z) (not (r3 ?x ?z))))))
   0.000723 (and (r1 ?y ?y) (forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (r0 ?y ?z) (not (r1 ?y ?z)) (r3 ?x ?z) (r3 ?z ?x)) (and (r0 ?x ?z) (not (r3 ?x ?z))))))
  ))
 ; pick-place-g0-r0-leaf2: execute with g=0 r=0; stands for offsets (g=0,r=0)
 ;   support=1168 p=0.7628 lifted effects=1
 ;   other outcomes: 0.147:{(r0 ?x ?y) (not (r3 ?x ?y))}, 0.022:{-}, 0.018:{-} ...
 (:action pick-place-g0-r0-leaf2
  :parameters (?x - block ?y - block)
  :precondition (and (not (= ?x ?y)) (not (r0 ?x ?y)) (not (r1 ?x ?x)) (r3 ?y ?x))
  :effect (probabilistic
   0.762842 (and (r0 ?x ?y) (not (r1 ?x ?y)) (not (r3 ?x ?y)) (forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (r0 ?y ?z) (not (r1 ?y ?z)) (r3 ?x ?z) (r3 ?z ?x)) (and (r0 ?x ?z) (not (r3 ?x ?z))))))
   0.147260 (and (r0 ?x ?y) (not (r3 ?x ?y)) (forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (r0 ?y ?z) (not (r1 ?y ?z)) (r3 ?x ?z) (r3 ?z ?x)) (and (r0 ?x ?z) (not (r3 ?x ?z))))))
   0.022260 (and (forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (r0 ?y ?z) (not (r1 ?y ?z)) (r3 ?x ?z) (r3 ?z ?x)) (and (r0 ?x ?z) (not (r3 ?x ?z))))))
   0.013698 (and (r0 ?x ?y) (not (r1 ?x ?y)) (forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (r0 ?y ?z) (not (r1 ?y ?z)) (r3 ?x ?z) (r3 ?z ?x)) (and (r0 ?x ?z) (not (r3 ?x ?z))))))
   0.012842 (and (r1 ?x ?x) (forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (r0 ?y ?z) (not (r1 ?y ?z)) (r3 ?x ?z) (r3 ?z ?x)) (and (r0 ?x ?z) (not (r3 ?x ?z))))))
   0.007705 (and (not (r3 ?x ?y)) (forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (r0 ?y ?z) (not (r1 ?y ?z)) (r3 ?x ?z) (r3 ?z ?x)) (and (r0 ?x ?z) (not (r3 ?x ?z))))))
   0.006849 (and (r0 ?x ?y) (forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (r0 ?y ?z) (not (r1 ?y ?z)) (r3 ?x ?z) (r3 ?z ?x)) (and (r0 ?x ?z) (not (r3 ?x ?z))))))
   0.002568 (and (r0 ?x ?y) (not (r0 ?y ?x)) (not (r1 ?x ?y)) (not (r3 ?x ?y)) (forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (r0 ?y ?z) (not (r1 ?y ?z)) (r3 ?x ?z) (r3 ?z ?x)) (and (r0 ?x ?z) (not (r3 ?x ?z))))))
   0.001712 (and (r0 ?x ?y) (r1 ?x ?x) (not (r3 ?x ?y)) (forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (r0 ?y ?z) (not (r1 ?y ?z)) (r3 ?x ?z) (r3 ?z ?x)) (and (r0 ?x ?z) (not (r3 ?x ?z))))))
   0.000856 (and (r0 ?x ?y) (not (r1 ?x ?y)) (not (r1 ?y ?y)) (not (r3 ?x ?y)) (forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (r0 ?y ?z) (not (r1 ?y ?z)) (r3 ?x ?z) (r3 ?z ?x)) (and (r0 ?x ?z) (not (r3 ?x ?z))))))
   0.000856 (and (r1 ?x ?x) (not (r1 ?y ?y)) (forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (r0 ?y ?z) (not (r1 ?y ?z)) (r3 ?x ?z) (r3 ?z ?x)) (and (r0 ?x ?z) (not (r3 ?x ?z))))))
   0.000856 (and (r3 ?x ?y) (forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (r0 ?y ?z) (not (r1 ?y ?z)) (r3 ?x ?z) (r3 ?z ?x)) (and (r0 ?x ?z) (not (r3 ?x ?z))))))
   0.000856 (and (r0 ?x ?y) (not (r1 ?x ?y)) (r1 ?y ?y) (not (r3 ?x ?y)) (forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (r0 ?y ?z) (not (r1 ?y ?z)) (r3 ?x ?z) (r3 ?z ?x)) (and (r0 ?x ?z) (not (r3 ?x ?z))))))
   0.000856 (and (r0 ?x ?y) (r1 ?y ?y) (not (r3 ?x ?y)) (forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (r0 ?y ?z) (not (r1 ?y ?z)) (r3 ?x ?z) (r3 ?z ?x)) (and (r0 ?x ?z) (not (r3 ?x ?z))))))
  ))
 ; pick-place-gm1-rm1-leaf1: execute with g=-1 r=-1; stands for offsets (g=-1,r=-1) (g=1,r=1)
 ;   support=1957 p=0.8140 lifted effects=0
 ;   other outcomes: 0.061:{(r0 ?x ?y) (not (r3 ?x ?y))}, 0.042:{-}, 0.034:{-} ...
 (:action pick-place-gm1-rm1-leaf1
  :parameters (?x - block ?y - block)
  :precondition (and (not (= ?x ?y)) (b0 ?x) (not (r0 ?x ?y)) (r3 ?y ?x) (not (exists (?z - block) (and (not (= ?z ?x)) (not (= ?z ?y)) (r0 ?z ?y)))))
  :effect (probabilistic
   0.814001 (and (r0 ?x ?y) (not (r1 ?x ?y)) (not (r3 ?x ?y)))
   0.061318 (and (r0 ?x ?y) (not (r3 ?x ?y)))
   0.018906 (and (r0 ?x ?y) (not (r1 ?x ?y)))
   0.005620 (and (not (r3 ?x ?y)))
   0.004087 (and (r1 ?x ?x))
   0.002043 (and (r1 ?y ?y))
   0.001532 (and (not (r3 ?x ?x)))
   0.001532 (and (r0 ?x ?y))
   0.001532 (and (r3 ?x ?y))
   0.001532 (and (r0 ?x ?x))
   0.001021 (and (not (r1 ?y ?y)))
   0.001021 (and (r0 ?x ?y) (not (r1 ?x ?x)) (not (r1 ?x ?y)) (not (r3 ?x ?y)))
   0.001021 (and (not (r1 ?x ?x)))
   0.001021 (and (not (r0 ?x ?x)))
   0.001021 (and (r0 ?x ?y) (not (r0 ?y ?x)) (not (r1 ?x ?y)) (not (r3 ?x ?y)))
   0.001021 (and (not (r0 ?x ?x)) (r1 ?x ?x) (r3 ?x ?x))
   0.001021 (and (r0 ?x ?y) (r1 ?y ?y) (not (r3 ?x ?y)))
   0.000510 (and (r0 ?y ?x) (not (r1 ?y ?y)) (not (r3 ?y ?x)))
   0.000510 (and (r0 ?x ?y) (not (r1 ?x ?x)) (not (r3 ?x ?y)))
   0.000510 (and (r0 ?x ?y) (not (r1 ?x ?x)) (not (r1 ?x ?y)))
   0.000510 (and (not (r3 ?y ?x)))
   0.000510 (and (r0 ?x ?y) (not (r0 ?y ?x)) (not (r3 ?x ?y)))
   0.000510 (and (not (r0 ?x ?x)) (r1 ?x ?x))
   0.000510 (and (r1 ?y ?y) (r3 ?x ?y))
   0.000510 (and (not (r0 ?x ?x)) (r1 ?x ?x) (r1 ?y ?y))
   0.000510 (and (r1 ?x ?x) (r1 ?y ?y))
  ))
 ; pick-place-gm1-rm1-leaf2: execute with g=-1 r=-1; stands for offsets (g=-1,r=-1) (g=1,r=1)
 ;   support=259 p=0.6873 lifted effects=0
 ;   other outcomes: 0.089:{-}, 0.058:{(r0 ?x ?y) (not (r1 ?x ?y)) (not (r3 ?x ?y))}, 0.046:{(not (r3 ?x ?y))} ...
 (:action pick-place-gm1-rm1-leaf2
  :parameters (?x - block ?y - block)
  :precondition (and (not (= ?x ?y)) (b0 ?x) (not (r0 ?x ?y)) (r3 ?y ?x) (exists (?z - block) (and (not (= ?z ?x)) (not (= ?z ?y)) (r0 ?z ?y))))
  :effect (probabilistic
   0.687258 (and (r0 ?x ?y) (not (r3 ?x ?y)))
   0.057915 (and (r0 ?x ?y) (not (r1 ?x ?y)) (not (r3 ?x ?y)))
   0.046332 (and (not (r3 ?x ?y)))
   0.046332 (and (r0 ?x ?y))
   0.011583 (and (r1 ?x ?x))
   0.003861 (and (not (r1 ?x ?x)) (r3 ?x ?y))
   0.003861 (and (not (r0 ?x ?x)))
   0.003861 (and (r0 ?x ?x))
   0.003861 (and (r0 ?x ?y) (r1 ?x ?x))
  ))
 ; pick-place-g1-rm1-leaf1: execute with g=1 r=-1; stands for offsets (g=1,r=-1)
 ;   support=453 p=0.7748 lifted effects=0
 ;   other outcomes: 0.064:{-}, 0.057:{(r0 ?x ?y) (not (r1 ?x ?y)) (not (r3 ?x ?y))}, 0.053:{-} ...
 (:action pick-place-g1-rm1-leaf1
  :parameters (?x - block ?y - block)
  :precondition (and (not (= ?x ?y)) (b0 ?x) (b0 ?y) (r3 ?x ?y) (r3 ?y ?x))
  :effect (probabilistic
   0.774834 (and (r0 ?x ?y) (not (r3 ?x ?y)))
   0.057395 (and (r0 ?x ?y) (not (r1 ?x ?y)) (not (r3 ?x ?y)))
   0.017660 (and (r0 ?x ?y))
   0.006622 (and (r1 ?x ?x))
   0.004415 (and (not (r0 ?y ?x)))
   0.004415 (and (not (r3 ?x ?y)))
   0.002207 (and (not (r1 ?y ?y)))
   0.002207 (and (not (r1 ?x ?x)))
   0.002207 (and (r0 ?x ?y) (not (r1 ?x ?x)))
   0.002207 (and (not (r3 ?y ?x)))
   0.002207 (and (r0 ?y ?y))
   0.002207 (and (not (r0 ?y ?x)) (r1 ?y ?y))
   0.002207 (and (r0 ?x ?y) (r1 ?y ?y) (not (r3 ?x ?y)))
   0.002207 (and (r0 ?x ?y) (r0 ?y ?x) (r1 ?x ?x) (r1 ?y ?y) (not (r3 ?x ?y)) (not (r3 ?y ?x)))
  ))
 ; pick-place-g1-rm1-leaf2: execute with g=1 r=-1; stands for offsets (g=1,r=-1)
 ;   support=300 p=0.6667 lifted effects=0
 ;   other outcomes: 0.100:{-}, 0.097:{-}, 0.050:{(r0 ?x ?y)} ...
 (:action pick-place-g1-rm1-leaf2
  :parameters (?x - block ?y - block)
  :precondition (and (not (= ?x ?y)) (b0 ?x) (b0 ?y) (not (r3 ?x ?y)))
  :effect (probabilistic
   0.666666 (and (r1 ?x ?y))
   0.050000 (and (r0 ?x ?y))
   0.026666 (and (not (r0 ?x ?y)) (r1 ?x ?y) (r3 ?x ?y))
   0.013333 (and (r1 ?x ?y) (r3 ?x ?y))
   0.010000 (and (not (r0 ?x ?y)) (r3 ?x ?y))
   0.010000 (and (not (r0 ?x ?y)) (r1 ?x ?x) (r1 ?x ?y) (r3 ?x ?y))
   0.006666 (and (not (r0 ?x ?y)) (r1 ?x ?y) (r1 ?y ?y) (r3 ?x ?y))
   0.003333 (and (not (r0 ?y ?x)))
   0.003333 (and (r3 ?x ?y))
   0.003333 (and (not (r0 ?y ?x)) (r3 ?y ?x))
   0.003333 (and (not (r0 ?x ?x)) (not (r0 ?x ?y)) (r1 ?x ?x) (r3 ?x ?y))
   0.003333 (and (r1 ?x ?x) (r3 ?x ?y))
   0.003333 (and (not (r0 ?x ?y)) (r1 ?x ?y) (r1 ?y ?y) (r3 ?x ?y) (r3 ?y ?y))
  ))
 ; pick-place-g1-rm1-leaf3: execute with g=1 r=-1; stands for offsets (g=1,r=-1)
 ;   support=288 p=0.5174 lifted effects=0
 ;   other outcomes: 0.406:{(not (r0 ?x ?y)) (r1 ?x ?y) (r3 ?x ?y)}, 0.021:{(r3 ?x ?y)}, 0.017:{-} ...
 (:action pick-place-g1-rm1-leaf3
  :parameters (?x - block ?y - block)
  :precondition (and (not (= ?x ?y)) (b0 ?x) (not (b0 ?y)) (not (r3 ?x ?y)))
  :effect (probabilistic
   0.517361 (and (not (r0 ?x ?y)) (r3 ?x ?y))
   0.406250 (and (not (r0 ?x ?y)) (r1 ?x ?y) (r3 ?x ?y))
   0.020833 (and (r3 ?x ?y))
   0.006944 (and (r1 ?y ?y))
   0.003472 (and (not (r1 ?x ?x)))
   0.003472 (and (not (r0 ?x ?y)) (r0 ?y ?x) (r1 ?x ?y) (not (r1 ?y ?x)) (r3 ?x ?y) (not (r3 ?y ?x)))
   0.003472 (and (not (r0 ?x ?y)) (r0 ?y ?x) (r1 ?x ?y) (r3 ?x ?y) (not (r3 ?y ?x)))
   0.003472 (and (not (r0 ?x ?x)) (not (r0 ?x ?y)) (r1 ?x ?x) (r3 ?x ?y))
   0.003472 (and (not (r0 ?x ?y)) (r1 ?x ?x) (r3 ?x ?y))
   0.003472 (and (not (r0 ?x ?x)) (not (r0 ?x ?y)) (r1 ?x ?x) (r1 ?x ?y) (r3 ?x ?x) (r3 ?x ?y))
  ))
 ; pick-place-g1-r0-leaf1: execute with g=1 r=0; stands for offsets (g=1,r=0) (g=-1,r=0)
 ;   support=1145 p=0.8262 lifted effects=0
 ;   other outcomes: 0.057:{-}, 0.041:{-}, 0.038:{(r0 ?x ?y) (not (r1 ?x ?y)) (not (r3 ?x ?y))} ...
 (:action pick-place-g1-r0-leaf1
  :parameters (?x - block ?y - block)
  :precondition (and (not (= ?x ?y)) (b0 ?x) (r1 ?y ?y) (r3 ?x ?y))
  :effect (probabilistic
   0.826200 (and (r0 ?x ?y) (not (r3 ?x ?y)))
   0.038427 (and (r0 ?x ?y) (not (r1 ?x ?y)) (not (r3 ?x ?y)))
   0.009606 (and (r1 ?x ?x))
   0.003493 (and (not (r3 ?x ?y)))
   0.002620 (and (not (r1 ?y ?y)))
   0.002620 (and (not (r1 ?x ?x)))
   0.002620 (and (r0 ?x ?y))
   0.002620 (and (r0 ?x ?y) (r0 ?y ?x) (r1 ?x ?x) (not (r3 ?x ?y)) (not (r3 ?y ?x)))
   0.002620 (and (r0 ?x ?y) (r1 ?x ?x) (not (r3 ?x ?y)))
   0.001746 (and (not (r0 ?y ?x)))
   0.001746 (and (not (r0 ?y ?x)) (r3 ?y ?x))
   0.001746 (and (not (r0 ?x ?x)) (r1 ?x ?x) (r3 ?x ?x))
   0.000873 (and (not (r1 ?y ?y)) (r3 ?y ?x))
   0.000873 (and (not (r0 ?y ?y)) (r1 ?x ?x))
   0.000873 (and (not (r0 ?x ?x)))
   0.000873 (and (r0 ?y ?x) (not (r3 ?y ?x)))
   0.000873 (and (not (r0 ?y ?x)) (r1 ?y ?x) (r3 ?y ?x))
   0.000873 (and (r0 ?x ?x))
   0.000873 (and (r3 ?y ?y))
  ))
 ; pick-place-g1-r0-leaf2: execute with g=1 r=0; stands for offsets (g=1,r=0) (g=-1,r=0)
 ;   support=1033 p=0.6757 lifted effects=0
 ;   other outcomes: 0.143:{(r0 ?x ?y) (not (r3 ?x ?y))}, 0.057:{-}, 0.044:{-} ...
 (:action pick-place-g1-r0-leaf2
  :parameters (?x - block ?y - block)
  :precondition (and (not (= ?x ?y)) (b0 ?x) (not (r0 ?y ?x)) (not (r1 ?y ?y)) (r3 ?x ?y))
  :effect (probabilistic
   0.675701 (and (r0 ?x ?y) (not (r1 ?x ?y)) (not (r3 ?x ?y)))
   0.143272 (and (r0 ?x ?y) (not (r3 ?x ?y)))
   0.021297 (and (not (r3 ?x ?y)))
   0.011616 (and (r1 ?x ?x))
   0.009680 (and (not (r3 ?x ?y)) (r3 ?y ?x))
   0.007744 (and (r1 ?x ?x) (r3 ?y ?x))
   0.004840 (and (r1 ?y ?y))
   0.002904 (and (not (r0 ?x ?x)))
   0.002904 (and (r1 ?x ?x) (not (r3 ?x ?y)) (r3 ?y ?x))
   0.001936 (and (r0 ?x ?y) (not (r1 ?x ?x)) (not (r1 ?x ?y)) (not (r3 ?x ?y)))
   0.001936 (and (r0 ?y ?x) (not (r1 ?y ?x)))
   0.001936 (and (r0 ?x ?y) (not (r1 ?x ?y)) (not (r3 ?x ?y)) (r3 ?y ?x))
   0.001936 (and (r0 ?x ?x))
   0.001936 (and (r0 ?x ?y) (r1 ?x ?x) (not (r3 ?x ?y)))
   0.000968 (and (not (r3 ?x ?x)))
   0.000968 (and (not (r1 ?x ?x)))
   0.000968 (and (not (r1 ?x ?y)) (not (r3 ?x ?y)))
   0.000968 (and (r0 ?x ?y))
   0.000968 (and (r0 ?y ?x))
   0.000968 (and (r3 ?y ?x))
   0.000968 (and (not (r0 ?x ?x)) (r1 ?x ?x))
   0.000968 (and (r0 ?x ?y) (not (r1 ?x ?y)) (r1 ?y ?y) (not (r3 ?x ?y)))
   0.000968 (and (r0 ?x ?y) (r1 ?y ?y) (not (r3 ?x ?y)))
   0.000968 (and (r1 ?y ?y) (r3 ?y ?x))
  ))
 ; pick-place-g1-r0-leaf3: execute with g=1 r=0; stands for offsets (g=1,r=0) (g=-1,r=0)
 ;   support=200 p=0.9350 lifted effects=0
 ;   other outcomes: 0.065:{-}
 (:action pick-place-g1-r0-leaf3
  :parameters (?x - block ?y - block)
  :precondition (and (not (= ?x ?y)) (b0 ?x) (not (r1 ?x ?y)) (r1 ?y ?y) (not (r3 ?x ?y)))
  :effect (probabilistic
   0.935000 (and (r1 ?x ?y))
  ))
 ; pick-place-gm1-r1-leaf1: execute with g=-1 r=1; stands for offsets (g=-1,r=1)
 ;   support=514 p=0.7471 lifted effects=0
 ;   other outcomes: 0.084:{-}, 0.072:{-}, 0.037:{(r0 ?x ?y) (not (r1 ?x ?y)) (not (r3 ?x ?y))} ...
 (:action pick-place-gm1-r1-leaf1
  :parameters (?x - block ?y - block)
  :precondition (and (not (= ?x ?y)) (b0 ?x) (b0 ?y) (not (r0 ?x ?y)) (r3 ?y ?x))
  :effect (probabilistic
   0.747081 (and (not (r3 ?x ?y)))
   0.036964 (and (r0 ?x ?y) (not (r1 ?x ?y)) (not (r3 ?x ?y)))
   0.017509 (and (r1 ?x ?x))
   0.009727 (and (r0 ?x ?y) (not (r3 ?x ?y)))
   0.007782 (and (r1 ?y ?y))
   0.007782 (and (r1 ?x ?x) (r1 ?y ?y))
   0.003891 (and (not (r1 ?x ?x)))
   0.001945 (and (r0 ?y ?x) (not (r1 ?y ?y)) (not (r3 ?y ?x)))
   0.001945 (and (not (r1 ?y ?y)) (not (r3 ?x ?y)))
   0.001945 (and (not (r1 ?y ?y)))
   0.001945 (and (not (r3 ?x ?x)))
   0.001945 (and (r0 ?x ?y) (not (r0 ?y ?x)) (not (r1 ?x ?y)) (not (r3 ?x ?y)))
   0.001945 (and (r0 ?x ?y) (r0 ?y ?x) (r1 ?x ?x) (not (r3 ?x ?y)) (not (r3 ?y ?x)))
   0.001945 (and (r1 ?x ?x) (not (r3 ?x ?y)))
  ))
 ; pick-place-gm1-r1-leaf2: execute with g=-1 r=1; stands for offsets (g=-1,r=1)
 ;   support=328 p=0.5305 lifted effects=0
 ;   other outcomes: 0.384:{(not (r0 ?x ?y)) (r1 ?x ?y) (r3 ?x ?y)}, 0.034:{-}, 0.027:{-} ...
 (:action pick-place-gm1-r1-leaf2
  :parameters (?x - block ?y - block)
  :precondition (and (not (= ?x ?y)) (b0 ?x) (r0 ?x ?y) (not (r1 ?x ?y)))
  :effect (probabilistic
   0.530487 (and (not (r0 ?x ?y)) (r1 ?x ?y))
   0.384146 (and (not (r0 ?x ?y)) (r1 ?x ?y) (r3 ?x ?y))
   0.006097 (and (not (r0 ?x ?y)) (r0 ?y ?x) (r1 ?x ?y) (r3 ?x ?y) (not (r3 ?y ?x)))
   0.006097 (and (not (r0 ?x ?y)) (r1 ?x ?x) (r1 ?x ?y) (r3 ?x ?y))
   0.006097 (and (not (r0 ?x ?y)) (r1 ?x ?y) (r1 ?y ?y) (r3 ?x ?y))
   0.003048 (and (not (r0 ?x ?y)) (r1 ?x ?x) (r1 ?x ?y))
   0.003048 (and (r0 ?y ?x) (r1 ?x ?x) (r1 ?x ?y) (r1 ?y ?y) (not (r3 ?y ?x)))
  ))
 ; pick-place-gm1-r1-leaf3: execute with g=-1 r=1; stands for offsets (g=-1,r=1)
 ;   support=204 p=0.6471 lifted effects=0
 ;   other outcomes: 0.206:{(not (r0 ?x ?y))}, 0.039:{-}, 0.034:{-} ...
 (:action pick-place-gm1-r1-leaf3
  :parameters (?x - block ?y - block)
  :precondition (and (not (= ?x ?y)) (b0 ?x) (r0 ?x ?y) (r1 ?x ?y))
  :effect (probabilistic
   0.647058 (and (not (r0 ?x ?y)) (r3 ?x ?y))
   0.205882 (and (not (r0 ?x ?y)))
   0.014705 (and (not (r0 ?x ?y)) (r1 ?x ?x))
   0.014705 (and (not (r0 ?x ?y)) (r1 ?x ?x) (r3 ?x ?y))
   0.009803 (and (not (r0 ?y ?x)) (r3 ?y ?x))
   0.009803 (and (not (r0 ?x ?y)) (not (r0 ?y ?x)) (r3 ?x ?y) (r3 ?y ?x))
   0.009803 (and (r1 ?y ?y))
   0.004901 (and (not (r1 ?x ?x)))
   0.004901 (and (not (r0 ?x ?y)) (not (r3 ?x ?y)))
   0.004901 (and (not (r1 ?x ?y)))
  ))
 ; put-down-g0-leaf1: execute with g=0 r=2; stands for offsets (g=0,r=2)
 ;   support=793 p=0.9861 lifted effects=3
 ;   other outcomes: 0.010:{(r1 ?x ?x)}, 0.003:{-}, 0.001:{(not (r1 ?x ?x))}
 (:action put-down-g0-leaf1
  :parameters (?x - block)
  :precondition (and (b0 ?x) (exists (?z - block) (and (not (= ?z ?x)) (r0 ?x ?z))))
  :effect (probabilistic
   0.986128 (and (forall (?z - block) (when (and (not (= ?z ?x)) (not (r1 ?x ?z))) (and (not (r0 ?x ?z)) (r1 ?x ?z) (r3 ?x ?z)))) (forall (?z - block) (when (and (not (= ?z ?x)) (r0 ?x ?z) (r1 ?x ?z) (not (r3 ?x ?z)) (r3 ?z ?x)) (and (not (r0 ?x ?z)) (r3 ?x ?z)))) (forall (?z - block ?w - block) (when (and (not (= ?z ?x)) (not (= ?w ?x)) (not (= ?w ?z)) (r0 ?x ?w) (r0 ?z ?w) (r0 ?z ?x) (r1 ?z ?w)) (and (not (r0 ?z ?w)) (r3 ?z ?w)))))
   0.010088 (and (r1 ?x ?x) (forall (?z - block) (when (and (not (= ?z ?x)) (not (r1 ?x ?z))) (and (not (r0 ?x ?z)) (r1 ?x ?z) (r3 ?x ?z)))) (forall (?z - block) (when (and (not (= ?z ?x)) (r0 ?x ?z) (r1 ?x ?z) (not (r3 ?x ?z)) (r3 ?z ?x)) (and (not (r0 ?x ?z)) (r3 ?x ?z)))) (forall (?z - block ?w - block) (when (and (not (= ?z ?x)) (not (= ?w ?x)) (not (= ?w ?z)) (r0 ?x ?w) (r0 ?z ?w) (r0 ?z ?x) (r1 ?z ?w)) (and (not (r0 ?z ?w)) (r3 ?z ?w)))))
   0.001261 (and (not (r1 ?x ?x)) (forall (?z - block) (when (and (not (= ?z ?x)) (not (r1 ?x ?z))) (and (not (r0 ?x ?z)) (r1 ?x ?z) (r3 ?x ?z)))) (forall (?z - block) (when (and (not (= ?z ?x)) (r0 ?x ?z) (r1 ?x ?z) (not (r3 ?x ?z)) (r3 ?z ?x)) (and (not (r0 ?x ?z)) (r3 ?x ?z)))) (forall (?z - block ?w - block) (when (and (not (= ?z ?x)) (not (= ?w ?x)) (not (= ?w ?z)) (r0 ?x ?w) (r0 ?z ?w) (r0 ?z ?x) (r1 ?z ?w)) (and (not (r0 ?z ?w)) (r3 ?z ?w)))))
  ))
 ; put-down-g0-leaf2: execute with g=0 r=2; stands for offsets (g=0,r=2)
 ;   support=613 p=0.9902 lifted effects=3
 ;   other outcomes: 0.010:{-}
 (:action put-down-g0-leaf2
  :parameters (?x - block)
  :precondition (and (not (b0 ?x)) (exists (?z - block) (and (not (= ?z ?x)) (r0 ?x ?z))))
  :effect (probabilistic
   0.990212 (and (r1 ?x ?x) (forall (?z - block) (when (and (not (= ?z ?x)) (not (r1 ?x ?z))) (and (not (r0 ?x ?z)) (r1 ?x ?z) (r3 ?x ?z)))) (forall (?z - block) (when (and (not (= ?z ?x)) (r0 ?x ?z) (r1 ?x ?z) (not (r3 ?x ?z)) (r3 ?z ?x)) (and (not (r0 ?x ?z)) (r3 ?x ?z)))) (forall (?z - block ?w - block) (when (and (not (= ?z ?x)) (not (= ?w ?x)) (not (= ?w ?z)) (r0 ?x ?w) (r0 ?z ?w) (r0 ?z ?x) (r1 ?z ?w)) (and (not (r0 ?z ?w)) (r3 ?z ?w)))))
   0.009787 (and (forall (?z - block) (when (and (not (= ?z ?x)) (not (r1 ?x ?z))) (and (not (r0 ?x ?z)) (r1 ?x ?z) (r3 ?x ?z)))) (forall (?z - block) (when (and (not (= ?z ?x)) (r0 ?x ?z) (r1 ?x ?z) (not (r3 ?x ?z)) (r3 ?z ?x)) (and (not (r0 ?x ?z)) (r3 ?x ?z)))) (forall (?z - block ?w - block) (when (and (not (= ?z ?x)) (not (= ?w ?x)) (not (= ?w ?z)) (r0 ?x ?w) (r0 ?z ?w) (r0 ?z ?x) (r1 ?z ?w)) (and (not (r0 ?z ?w)) (r3 ?z ?w)))))
  ))
)
