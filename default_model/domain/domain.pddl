; Domain learned by symbolic.operators from binarised Relational DeepSym symbols.
; 4 object-symbol bits, 4 relation heads, 23 operators.
; Predicates: (b<i> ?a) = object-symbol bit i of ?a is on;
;             (r<h> ?a ?b) = relation head h holds from ?a to ?b.
; Actions: pick ?x at grasp offset g, release on ?y at release offset r; the name
;   carries the offsets to execute (gm1 = -1); other offsets it stands for are listed.
;   support = training transitions in the tree leaf, p = share with exactly these effects.
(define (domain learned-domain)
 (:requirements :strips :typing :negative-preconditions :equality :existential-preconditions)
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
 ; pick-place-g0-r1-leaf1: execute with g=0 r=1; stands for offsets (g=0,r=1)
 ;   support=923 p=0.7302 lifted effects=0
 ;   other outcomes: 0.063:{(r0 ?x ?y) (not (r2 ?x ?y)) (r3 ?x ?y)}, 0.053:{(r1 ?x ?x)}, 0.025:{(not (b0 ?x)) (b1 ?x) (not (r2 ?x ?y)) (r3 ?x ?y)} ...
 (:action pick-place-g0-r1-leaf1
  :parameters ( ?x - block ?y - block)
  :precondition (and (not (= ?x ?y)) (not (b2 ?y)) (not (r1 ?x ?x)) (r2 ?y ?x) (not (r3 ?x ?y)))
  :effect (and (not (r2 ?x ?y)) (r3 ?x ?y)))
 ; pick-place-g0-r1-leaf2: execute with g=0 r=1; stands for offsets (g=0,r=1)
 ;   support=839 p=0.7294 lifted effects=0
 ;   other outcomes: 0.083:{(r0 ?x ?y) (not (r1 ?x ?x)) (not (r1 ?x ?y)) (not (r2 ?x ?y)) (r3 ?x ?y)}, 0.060:{(not (r1 ?x ?x)) (r2 ?x ?x)}, 0.021:{(r0 ?x ?y) (not (r1 ?x ?x)) (not (r1 ?x ?y)) (r2 ?x ?x) (not (r2 ?x ?y)) (r3 ?x ?y)} ...
 (:action pick-place-g0-r1-leaf2
  :parameters ( ?x - block ?y - block)
  :precondition (and (not (= ?x ?y)) (not (b3 ?y)) (r1 ?x ?x) (r2 ?y ?x))
  :effect (and (not (r1 ?x ?x)) (not (r1 ?x ?y)) (not (r2 ?x ?y)) (r3 ?x ?y)))
 ; pick-place-g0-r1-leaf3: execute with g=0 r=1; stands for offsets (g=0,r=1)
 ;   support=710 p=0.6521 lifted effects=0
 ;   other outcomes: 0.059:{(not (r1 ?x ?y)) (r3 ?x ?y)}, 0.041:{(r0 ?x ?y) (not (r1 ?x ?y)) (not (r2 ?x ?y)) (r3 ?x ?y)}, 0.025:{(r1 ?y ?x) (not (r3 ?y ?x))} ...
 (:action pick-place-g0-r1-leaf3
  :parameters ( ?x - block ?y - block)
  :precondition (and (not (= ?x ?y)) (b2 ?y) (not (r1 ?x ?x)) (r2 ?y ?x) (not (r3 ?x ?y)))
  :effect (and (not (r1 ?x ?y)) (not (r2 ?x ?y)) (r3 ?x ?y)))
 ; pick-place-g1-rm1-leaf1: execute with g=1 r=-1; stands for offsets (g=1,r=-1)
 ;   support=669 p=0.5740 lifted effects=0
 ;   other outcomes: 0.057:{-}, 0.055:{(not (r2 ?x ?y)) (r3 ?x ?y)}, 0.039:{(not (b0 ?y)) (b1 ?y) (r2 ?y ?x) (not (r3 ?y ?x))} ...
 (:action pick-place-g1-rm1-leaf1
  :parameters ( ?x - block ?y - block)
  :precondition (and (not (= ?x ?y)) (b2 ?x) (not (b3 ?y)) (r1 ?y ?x) (not (r3 ?x ?y)))
  :effect (and (b0 ?x) (not (b1 ?x)) (not (r2 ?x ?y)) (r3 ?x ?y)))
 ; pick-place-g1-rm1-leaf2: execute with g=1 r=-1; stands for offsets (g=1,r=-1)
 ;   support=389 p=0.6530 lifted effects=0
 ;   other outcomes: 0.069:{(b0 ?x) (not (b1 ?x)) (r1 ?x ?y) (not (r2 ?x ?y))}, 0.033:{(r1 ?x ?y)}, 0.023:{(b0 ?x) (not (b1 ?x)) (r1 ?x ?y) (not (r3 ?x ?y))} ...
 (:action pick-place-g1-rm1-leaf2
  :parameters ( ?x - block ?y - block)
  :precondition (and (not (= ?x ?y)) (b2 ?x) (not (r1 ?x ?y)) (r3 ?x ?y))
  :effect (and (b0 ?x) (not (b1 ?x)) (r1 ?x ?y)))
 ; pick-place-g1-rm1-leaf3: execute with g=1 r=-1; stands for offsets (g=1,r=-1)
 ;   support=236 p=0.7373 lifted effects=0
 ;   other outcomes: 0.140:{-}, 0.025:{(not (b0 ?x)) (b1 ?x) (r2 ?x ?y) (not (r3 ?x ?y))}, 0.021:{(b0 ?x) (not (b1 ?x)) (r2 ?x ?y) (not (r3 ?x ?y))} ...
 (:action pick-place-g1-rm1-leaf3
  :parameters ( ?x - block ?y - block)
  :precondition (and (not (= ?x ?y)) (b2 ?x) (not (r0 ?x ?y)) (r1 ?x ?y) (r3 ?x ?y))
  :effect (and (r2 ?x ?y) (not (r3 ?x ?y))))
 ; pick-place-g1-r1-leaf1: execute with g=1 r=1; stands for offsets (g=1,r=1) (g=-1,r=-1)
 ;   support=1711 p=0.6768 lifted effects=0
 ;   other outcomes: 0.100:{(not (r2 ?x ?y)) (r3 ?x ?y)}, 0.041:{(b0 ?x) (not (b1 ?x)) (r0 ?x ?y) (not (r2 ?x ?y)) (r3 ?x ?y)}, 0.038:{-} ...
 (:action pick-place-g1-r1-leaf1
  :parameters ( ?x - block ?y - block)
  :precondition (and (not (= ?x ?y)) (b2 ?x) (r1 ?y ?y) (not (r3 ?x ?y)))
  :effect (and (r0 ?x ?y) (not (r2 ?x ?y)) (r3 ?x ?y)))
 ; pick-place-g1-r1-leaf2: execute with g=1 r=1; stands for offsets (g=1,r=1) (g=-1,r=-1)
 ;   support=1113 p=0.7026 lifted effects=0
 ;   other outcomes: 0.063:{(not (r2 ?x ?y))}, 0.046:{-}, 0.033:{(not (b0 ?y)) (b1 ?y) (not (r1 ?x ?y)) (not (r2 ?x ?y)) (r2 ?y ?x) (r3 ?x ?y) (not (r3 ?y ?x))} ...
 (:action pick-place-g1-r1-leaf2
  :parameters ( ?x - block ?y - block)
  :precondition (and (not (= ?x ?y)) (b2 ?x) (r1 ?y ?x) (not (r1 ?y ?y)) (r2 ?x ?y) (not (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r3 ?y ?z)))))
  :effect (and (not (r1 ?x ?y)) (not (r2 ?x ?y)) (r3 ?x ?y)))
 ; pick-place-g1-r1-leaf3: execute with g=1 r=1; stands for offsets (g=1,r=1) (g=-1,r=-1)
 ;   support=318 p=0.6038 lifted effects=0
 ;   other outcomes: 0.182:{(r0 ?x ?y)}, 0.085:{-}, 0.050:{-} ...
 (:action pick-place-g1-r1-leaf3
  :parameters ( ?x - block ?y - block)
  :precondition (and (not (= ?x ?y)) (b2 ?x) (not (r0 ?x ?y)) (r1 ?y ?y) (r3 ?x ?y))
  :effect (and (b0 ?x) (not (b1 ?x)) (r0 ?x ?y)))
 ; pick-place-g1-r1-leaf4: execute with g=1 r=1; stands for offsets (g=1,r=1) (g=-1,r=-1)
 ;   support=275 p=0.5709 lifted effects=0
 ;   other outcomes: 0.193:{(not (b0 ?x)) (not (r0 ?x ?y))}, 0.153:{(not (b0 ?x)) (b1 ?x)}, 0.029:{(not (r0 ?x ?y))} ...
 (:action pick-place-g1-r1-leaf4
  :parameters ( ?x - block ?y - block)
  :precondition (and (not (= ?x ?y)) (b0 ?x) (b2 ?x) (r0 ?x ?y) (r1 ?y ?y) (r3 ?x ?y))
  :effect (and (not (b0 ?x)) (b1 ?x) (not (r0 ?x ?y))))
 ; pick-place-g1-r0-leaf1: execute with g=1 r=0; stands for offsets (g=1,r=0) (g=0,r=-1)
 ;   support=1582 p=0.5556 lifted effects=0
 ;   other outcomes: 0.162:{(b0 ?x) (r0 ?x ?y) (not (r2 ?x ?y)) (r3 ?x ?y)}, 0.080:{(r0 ?x ?y) (not (r2 ?x ?y)) (r3 ?x ?y)}, 0.036:{-} ...
 (:action pick-place-g1-r0-leaf1
  :parameters ( ?x - block ?y - block)
  :precondition (and (not (= ?x ?y)) (b2 ?x) (r1 ?y ?y) (not (r3 ?x ?y)))
  :effect (and (b0 ?x) (not (b1 ?x)) (r0 ?x ?y) (not (r2 ?x ?y)) (r3 ?x ?y)))
 ; pick-place-g1-r0-leaf2: execute with g=1 r=0; stands for offsets (g=1,r=0) (g=0,r=-1)
 ;   support=1087 p=0.6799 lifted effects=0
 ;   other outcomes: 0.046:{(r0 ?x ?y) (not (r1 ?x ?y)) (not (r2 ?x ?y)) (r3 ?x ?y)}, 0.035:{(not (r2 ?x ?y))}, 0.029:{(not (b0 ?x)) (b1 ?x) (not (r1 ?x ?y)) (not (r2 ?x ?y)) (r3 ?x ?y)} ...
 (:action pick-place-g1-r0-leaf2
  :parameters ( ?x - block ?y - block)
  :precondition (and (not (= ?x ?y)) (b2 ?x) (r1 ?y ?x) (not (r1 ?y ?y)) (r2 ?x ?y) (not (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r3 ?y ?z)))))
  :effect (and (not (r1 ?x ?y)) (not (r2 ?x ?y)) (r3 ?x ?y)))
 ; pick-place-g1-r0-leaf3: execute with g=1 r=0; stands for offsets (g=1,r=0) (g=0,r=-1)
 ;   support=323 p=0.5666 lifted effects=0
 ;   other outcomes: 0.211:{(b0 ?x) (r0 ?x ?y)}, 0.099:{(r0 ?x ?y)}, 0.040:{(b0 ?x) (not (b1 ?x))} ...
 (:action pick-place-g1-r0-leaf3
  :parameters ( ?x - block ?y - block)
  :precondition (and (not (= ?x ?y)) (not (b0 ?x)) (b2 ?x) (not (r0 ?x ?y)) (r1 ?y ?y) (r3 ?x ?y))
  :effect (and (b0 ?x) (not (b1 ?x)) (r0 ?x ?y)))
 ; pick-place-g1-r0-leaf4: execute with g=1 r=0; stands for offsets (g=1,r=0) (g=0,r=-1)
 ;   support=274 p=0.6679 lifted effects=0
 ;   other outcomes: 0.179:{(b0 ?x)}, 0.117:{-}, 0.018:{-} ...
 (:action pick-place-g1-r0-leaf4
  :parameters ( ?x - block ?y - block)
  :precondition (and (not (= ?x ?y)) (not (b0 ?x)) (b2 ?x) (r0 ?x ?y) (r1 ?y ?y) (r3 ?x ?y))
  :effect (and (b0 ?x) (not (b1 ?x))))
 ; pick-place-g0-r0-leaf1: execute with g=0 r=0; stands for offsets (g=0,r=0)
 ;   support=1150 p=0.8539 lifted effects=0
 ;   other outcomes: 0.042:{(not (r1 ?x ?x)) (not (r2 ?x ?y)) (r3 ?x ?y)}, 0.023:{(not (r1 ?x ?x))}, 0.022:{(not (r1 ?x ?x)) (r2 ?x ?x) (not (r2 ?x ?y)) (r3 ?x ?y)} ...
 (:action pick-place-g0-r0-leaf1
  :parameters ( ?x - block ?y - block)
  :precondition (and (not (= ?x ?y)) (r1 ?x ?x) (r1 ?y ?y))
  :effect (and (r0 ?x ?y) (not (r1 ?x ?x)) (not (r2 ?x ?y)) (r3 ?x ?y)))
 ; pick-place-g0-r0-leaf2: execute with g=0 r=0; stands for offsets (g=0,r=0)
 ;   support=862 p=0.7703 lifted effects=0
 ;   other outcomes: 0.092:{(not (r1 ?x ?x)) (not (r1 ?x ?y)) (not (r2 ?x ?y)) (r3 ?x ?y)}, 0.021:{(b0 ?x) (b2 ?x) (not (b3 ?x)) (r0 ?y ?x) (r2 ?x ?x)}, 0.020:{-} ...
 (:action pick-place-g0-r0-leaf2
  :parameters ( ?x - block ?y - block)
  :precondition (and (not (= ?x ?y)) (r1 ?x ?x) (not (r1 ?y ?y)) (r2 ?y ?x))
  :effect (and (r0 ?x ?y) (not (r1 ?x ?x)) (not (r1 ?x ?y)) (not (r2 ?x ?y)) (r3 ?x ?y)))
 ; pick-place-g0-r0-leaf3: execute with g=0 r=0; stands for offsets (g=0,r=0)
 ;   support=813 p=0.6974 lifted effects=0
 ;   other outcomes: 0.092:{(not (r2 ?x ?y)) (r3 ?x ?y)}, 0.052:{(b0 ?x) (not (b1 ?x)) (r0 ?x ?y) (not (r2 ?x ?y)) (r3 ?x ?y)}, 0.025:{-} ...
 (:action pick-place-g0-r0-leaf3
  :parameters ( ?x - block ?y - block)
  :precondition (and (not (= ?x ?y)) (not (r1 ?x ?x)) (r1 ?y ?y) (not (r3 ?x ?y)))
  :effect (and (r0 ?x ?y) (not (r2 ?x ?y)) (r3 ?x ?y)))
 ; pick-place-g0-r0-leaf4: execute with g=0 r=0; stands for offsets (g=0,r=0)
 ;   support=576 p=0.7014 lifted effects=0
 ;   other outcomes: 0.056:{(not (r2 ?x ?y))}, 0.056:{(r0 ?x ?y) (not (r1 ?x ?y)) (not (r2 ?x ?y)) (r3 ?x ?y)}, 0.036:{(not (b0 ?x)) (b1 ?x) (not (r1 ?x ?y)) (not (r2 ?x ?y)) (r3 ?x ?y)} ...
 (:action pick-place-g0-r0-leaf4
  :parameters ( ?x - block ?y - block)
  :precondition (and (not (= ?x ?y)) (not (r1 ?x ?x)) (not (r1 ?y ?y)) (r2 ?x ?y) (r2 ?y ?x) (not (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r3 ?y ?z)))))
  :effect (and (not (r1 ?x ?y)) (not (r2 ?x ?y)) (r3 ?x ?y)))
 ; pick-place-gm1-r0-leaf1: execute with g=-1 r=0; stands for offsets (g=-1,r=0)
 ;   support=821 p=0.7491 lifted effects=0
 ;   other outcomes: 0.050:{(r0 ?x ?y) (not (r2 ?x ?y)) (r3 ?x ?y)}, 0.044:{-}, 0.037:{(not (b0 ?x)) (b1 ?x) (not (r2 ?x ?y)) (r3 ?x ?y)} ...
 (:action pick-place-gm1-r0-leaf1
  :parameters ( ?x - block ?y - block)
  :precondition (and (not (= ?x ?y)) (b2 ?x) (r1 ?y ?y) (r2 ?x ?y))
  :effect (and (not (r2 ?x ?y)) (r3 ?x ?y)))
 ; pick-place-gm1-r0-leaf2: execute with g=-1 r=0; stands for offsets (g=-1,r=0)
 ;   support=790 p=0.5519 lifted effects=0
 ;   other outcomes: 0.049:{-}, 0.044:{(r0 ?x ?y) (not (r1 ?x ?y)) (not (r2 ?x ?y)) (r3 ?x ?y)}, 0.043:{(not (r1 ?x ?y)) (r3 ?x ?y)} ...
 (:action pick-place-gm1-r0-leaf2
  :parameters ( ?x - block ?y - block)
  :precondition (and (not (= ?x ?y)) (b2 ?x) (r1 ?x ?y) (not (r1 ?y ?y)) (r2 ?y ?x))
  :effect (and (not (r1 ?x ?y)) (not (r2 ?x ?y)) (r3 ?x ?y)))
 ; pick-place-gm1-r1-leaf1: execute with g=-1 r=1; stands for offsets (g=-1,r=1)
 ;   support=638 p=0.5831 lifted effects=0
 ;   other outcomes: 0.091:{-}, 0.064:{(not (r1 ?x ?y)) (not (r2 ?x ?y)) (r3 ?x ?y)}, 0.039:{(r1 ?y ?x) (not (r3 ?y ?x))} ...
 (:action pick-place-gm1-r1-leaf1
  :parameters ( ?x - block ?y - block)
  :precondition (and (not (= ?x ?y)) (b2 ?x) (not (b3 ?y)) (r2 ?x ?y) (r2 ?y ?x))
  :effect (and (not (r1 ?x ?y)) (r3 ?x ?y)))
 ; pick-place-gm1-r1-leaf2: execute with g=-1 r=1; stands for offsets (g=-1,r=1)
 ;   support=350 p=0.7657 lifted effects=0
 ;   other outcomes: 0.049:{-}, 0.046:{-}, 0.034:{(not (r0 ?x ?y)) (r2 ?x ?y)} ...
 (:action pick-place-gm1-r1-leaf2
  :parameters ( ?x - block ?y - block)
  :precondition (and (not (= ?x ?y)) (b2 ?x) (not (r1 ?x ?y)) (not (r2 ?x ?y)))
  :effect (and (r2 ?x ?y)))
 ; pick-place-gm1-r1-leaf4: execute with g=-1 r=1; stands for offsets (g=-1,r=1)
 ;   support=201 p=0.6667 lifted effects=0
 ;   other outcomes: 0.095:{(not (b0 ?x)) (b1 ?x) (not (r1 ?x ?y)) (r2 ?x ?y)}, 0.045:{(not (b0 ?x)) (b1 ?x) (r2 ?x ?y) (not (r3 ?x ?y))}, 0.020:{(b1 ?x) (r2 ?x ?y) (not (r3 ?x ?y))} ...
 (:action pick-place-gm1-r1-leaf4
  :parameters ( ?x - block ?y - block)
  :precondition (and (not (= ?x ?y)) (b2 ?x) (not (r0 ?x ?y)) (r1 ?x ?y) (not (r2 ?x ?y)))
  :effect (and (r2 ?x ?y) (not (r3 ?x ?y))))
)
