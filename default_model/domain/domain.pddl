; Domain learned by symbolic.operators from binarised Relational DeepSym symbols.
; 4 object-symbol bits, 4 relation heads, 17 operators.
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
 ;   support=687 p=0.7627 lifted effects=0
 ;   other outcomes: 0.058:{(not (b0 ?x)) (not (b1 ?x)) (not (b2 ?x)) (r1 ?x ?y)}, 0.026:{(not (b0 ?x)) (not (b1 ?x)) (not (b2 ?x)) (r1 ?x ?y) (r2 ?x ?x)}, 0.023:{(not (b1 ?x)) (not (b2 ?x)) (r1 ?x ?y) (r2 ?x ?x)} ...
 (:action pick-place-g0-r1-leaf1
  :parameters ( ?x - block ?y - block)
  :precondition (and (not (= ?x ?y)) (not (r0 ?x ?x)) (r0 ?y ?y) (not (r1 ?x ?y)) (r3 ?y ?x) (not (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r1 ?x ?z)))))
  :effect (and (r1 ?x ?y) (r2 ?x ?x)))
 ; pick-place-g0-r1-leaf2: execute with g=0 r=1; stands for offsets (g=0,r=1)
 ;   support=648 p=0.9444 lifted effects=0
 ;   other outcomes: 0.020:{-}, 0.017:{(not (b0 ?x)) (not (b1 ?x))}, 0.009:{-} ...
 (:action pick-place-g0-r1-leaf2
  :parameters ( ?x - block ?y - block)
  :precondition (and (not (= ?x ?y)) (b0 ?x) (b0 ?y) (r0 ?x ?x) (not (r2 ?y ?y)))
  :effect (and (not (b0 ?x)) (not (b1 ?x)) (not (r0 ?x ?y)) (r1 ?x ?y) (not (r3 ?x ?y))))
 ; pick-place-g1-rm1-leaf1: execute with g=1 r=-1; stands for offsets (g=1,r=-1)
 ;   support=261 p=0.7050 lifted effects=0
 ;   other outcomes: 0.065:{(b1 ?x) (b2 ?x) (b3 ?x) (not (r1 ?x ?y)) (r2 ?x ?x) (r2 ?x ?y) (r3 ?x ?y)}, 0.050:{(b2 ?x) (r0 ?x ?y) (not (r1 ?x ?y)) (r2 ?x ?x) (r2 ?x ?y) (r3 ?x ?x) (r3 ?x ?y)}, 0.027:{(b2 ?x) (not (r1 ?x ?y)) (r2 ?x ?x) (r2 ?x ?y) (r3 ?x ?y)} ...
 (:action pick-place-g1-rm1-leaf1
  :parameters ( ?x - block ?y - block)
  :precondition (and (not (= ?x ?y)) (not (r0 ?x ?x)) (r1 ?x ?y) (not (r2 ?x ?y)))
  :effect (and (b1 ?x) (b2 ?x) (not (r1 ?x ?y)) (r2 ?x ?x) (r2 ?x ?y) (r3 ?x ?y)))
 ; pick-place-g1-r1-leaf1: execute with g=1 r=1; stands for offsets (g=1,r=1) (g=-1,r=-1)
 ;   support=1566 p=0.7018 lifted effects=0
 ;   other outcomes: 0.033:{-}, 0.029:{(not (b0 ?x)) (not (b1 ?x)) (not (b2 ?x)) (r1 ?x ?y) (r2 ?x ?x)}, 0.024:{(not (b0 ?x)) (not (b1 ?x)) (not (b2 ?x)) (not (r0 ?x ?y)) (r1 ?x ?y) (r2 ?x ?x) (not (r3 ?x ?y))} ...
 (:action pick-place-g1-r1-leaf1
  :parameters ( ?x - block ?y - block)
  :precondition (and (not (= ?x ?y)) (b2 ?x) (not (r0 ?x ?x)) (not (r2 ?x ?x)) (r2 ?y ?y) (r3 ?y ?x))
  :effect (and (not (b0 ?x)) (not (b1 ?x)) (not (b2 ?x)) (r1 ?x ?y)))
 ; pick-place-g1-r1-leaf2: execute with g=1 r=1; stands for offsets (g=1,r=1) (g=-1,r=-1)
 ;   support=794 p=0.8086 lifted effects=0
 ;   other outcomes: 0.078:{(not (b0 ?x)) (not (b1 ?x)) (not (b2 ?x)) (not (r0 ?x ?y)) (r1 ?x ?y) (not (r3 ?x ?y))}, 0.028:{(not (b0 ?x)) (not (b1 ?x)) (not (b2 ?x)) (not (r0 ?x ?y)) (r1 ?x ?y) (r2 ?x ?x) (not (r2 ?x ?y)) (not (r3 ?x ?y))}, 0.025:{-} ...
 (:action pick-place-g1-r1-leaf2
  :parameters ( ?x - block ?y - block)
  :precondition (and (not (= ?x ?y)) (b2 ?x) (not (r0 ?x ?x)) (not (r2 ?x ?x)) (not (r2 ?y ?y)) (r3 ?y ?x))
  :effect (and (not (b0 ?x)) (not (b1 ?x)) (not (b2 ?x)) (not (r0 ?x ?y)) (r1 ?x ?y) (not (r2 ?x ?y)) (not (r3 ?x ?y))))
 ; pick-place-g1-r0-leaf1: execute with g=1 r=0; stands for offsets (g=1,r=0)
 ;   support=836 p=0.5526 lifted effects=0
 ;   other outcomes: 0.069:{(b0 ?x) (b1 ?x) (b2 ?x) (b3 ?x) (r1 ?x ?y) (r2 ?x ?x)}, 0.057:{(not (b0 ?x)) (b3 ?x) (r1 ?x ?y) (r2 ?x ?x)}, 0.050:{(not (b0 ?x)) (not (b1 ?x)) (r1 ?x ?y) (r2 ?x ?x) (r3 ?x ?x)} ...
 (:action pick-place-g1-r0-leaf1
  :parameters ( ?x - block ?y - block)
  :precondition (and (not (= ?x ?y)) (not (r0 ?x ?x)) (r0 ?y ?y) (not (r1 ?x ?y)) (not (r1 ?y ?x)))
  :effect (and (b3 ?x) (r1 ?x ?y) (r2 ?x ?x)))
 ; pick-place-g0-r0-leaf1: execute with g=0 r=0; stands for offsets (g=0,r=0)
 ;   support=1242 p=0.9163 lifted effects=0
 ;   other outcomes: 0.035:{(not (b0 ?x)) (not (b1 ?x))}, 0.024:{-}, 0.013:{-} ...
 (:action pick-place-g0-r0-leaf1
  :parameters ( ?x - block ?y - block)
  :precondition (and (not (= ?x ?y)) (b1 ?x) (r0 ?y ?y) (not (r1 ?y ?x)) (r3 ?x ?x))
  :effect (and (not (b0 ?x)) (not (b1 ?x)) (r1 ?x ?y)))
 ; pick-place-g0-r0-leaf2: execute with g=0 r=0; stands for offsets (g=0,r=0)
 ;   support=796 p=0.7764 lifted effects=0
 ;   other outcomes: 0.069:{-}, 0.067:{(not (b0 ?x)) (not (b1 ?x)) (not (r0 ?x ?y)) (r1 ?x ?y) (not (r2 ?x ?y)) (not (r3 ?x ?y))}, 0.025:{(not (b0 ?x)) (not (b1 ?x)) (r1 ?x ?y) (not (r3 ?x ?y))} ...
 (:action pick-place-g0-r0-leaf2
  :parameters ( ?x - block ?y - block)
  :precondition (and (not (= ?x ?y)) (b1 ?x) (r0 ?x ?x) (not (r0 ?y ?y)) (not (r1 ?y ?x)))
  :effect (and (not (b0 ?x)) (not (b1 ?x)) (not (r0 ?x ?y)) (r1 ?x ?y) (not (r3 ?x ?y))))
 ; pick-place-g0-r0-leaf3: execute with g=0 r=0; stands for offsets (g=0,r=0)
 ;   support=595 p=0.5361 lifted effects=0
 ;   other outcomes: 0.055:{(not (b0 ?x)) (not (b1 ?x)) (not (b2 ?x)) (not (r0 ?x ?y)) (r1 ?x ?y) (not (r3 ?x ?y))}, 0.050:{(not (b0 ?x)) (not (b1 ?x)) (not (b2 ?x)) (not (r0 ?x ?y)) (not (r2 ?x ?x)) (not (r2 ?x ?y)) (not (r3 ?x ?y))}, 0.044:{(not (b0 ?x)) (not (b1 ?x)) (not (b2 ?x)) (not (r0 ?x ?y)) (r1 ?x ?y) (not (r2 ?x ?x)) (not (r2 ?x ?y)) (not (r3 ?x ?y))} ...
 (:action pick-place-g0-r0-leaf3
  :parameters ( ?x - block ?y - block)
  :precondition (and (not (= ?x ?y)) (b1 ?x) (not (r0 ?x ?x)) (not (r0 ?y ?y)) (not (r1 ?y ?x)))
  :effect (and (not (b0 ?x)) (not (b1 ?x)) (not (b2 ?x)) (not (r0 ?x ?y)) (r1 ?x ?y) (not (r2 ?x ?y)) (not (r3 ?x ?y))))
 ; pick-place-g0-r0-leaf4: execute with g=0 r=0; stands for offsets (g=0,r=0)
 ;   support=587 p=0.8348 lifted effects=0
 ;   other outcomes: 0.036:{(not (b0 ?x)) (not (b1 ?x)) (not (b2 ?x)) (r1 ?x ?y) (r2 ?x ?x)}, 0.024:{(not (b0 ?x)) (not (b1 ?x)) (r1 ?x ?y) (r2 ?x ?x) (r3 ?x ?x)}, 0.022:{(not (b0 ?x)) (not (b1 ?x)) (not (b2 ?x))} ...
 (:action pick-place-g0-r0-leaf4
  :parameters ( ?x - block ?y - block)
  :precondition (and (not (= ?x ?y)) (b1 ?x) (r0 ?y ?y) (not (r1 ?y ?x)) (not (r2 ?x ?x)) (not (r3 ?x ?x)))
  :effect (and (not (b0 ?x)) (not (b1 ?x)) (not (b2 ?x)) (r1 ?x ?y)))
 ; pick-place-gm1-r0-leaf1: execute with g=-1 r=0; stands for offsets (g=-1,r=0)
 ;   support=763 p=0.6409 lifted effects=0
 ;   other outcomes: 0.035:{(not (b0 ?x)) (not (b1 ?x)) (not (b2 ?x)) (r1 ?x ?y)}, 0.029:{(r2 ?x ?x)}, 0.025:{-} ...
 (:action pick-place-gm1-r0-leaf1
  :parameters ( ?x - block ?y - block)
  :precondition (and (not (= ?x ?y)) (not (r0 ?x ?x)) (not (r1 ?x ?y)) (r2 ?y ?y) (r3 ?y ?x) (not (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r1 ?x ?z)))))
  :effect (and (r1 ?x ?y) (r2 ?x ?x)))
 ; pick-place-gm1-r0-leaf2: execute with g=-1 r=0; stands for offsets (g=-1,r=0)
 ;   support=572 p=0.6136 lifted effects=0
 ;   other outcomes: 0.091:{(not (r0 ?x ?y)) (r1 ?x ?y) (not (r2 ?x ?y)) (not (r3 ?x ?y))}, 0.031:{(not (b0 ?x)) (not (b1 ?x)) (not (b2 ?x)) (not (r0 ?x ?y)) (r1 ?x ?y) (not (r2 ?x ?x)) (not (r2 ?x ?y)) (not (r3 ?x ?y))}, 0.031:{(not (b1 ?x)) (not (b2 ?x)) (r1 ?x ?y) (not (r2 ?x ?x)) (not (r2 ?x ?y)) (not (r3 ?x ?y))} ...
 (:action pick-place-gm1-r0-leaf2
  :parameters ( ?x - block ?y - block)
  :precondition (and (not (= ?x ?y)) (not (r0 ?x ?x)) (not (r1 ?x ?y)) (not (r2 ?y ?y)) (r3 ?y ?x))
  :effect (and (not (b0 ?x)) (not (b1 ?x)) (not (b2 ?x)) (not (r0 ?x ?y)) (r1 ?x ?y) (not (r2 ?x ?y)) (not (r3 ?x ?y))))
 ; pick-place-gm1-r0-leaf3: execute with g=-1 r=0; stands for offsets (g=-1,r=0)
 ;   support=213 p=0.5117 lifted effects=0
 ;   other outcomes: 0.174:{(not (r2 ?x ?y))}, 0.127:{-}, 0.028:{-} ...
 (:action pick-place-gm1-r0-leaf3
  :parameters ( ?x - block ?y - block)
  :precondition (and (not (= ?x ?y)) (not (r0 ?x ?x)) (r1 ?x ?y) (not (r2 ?x ?x)) (r2 ?x ?y) (r3 ?y ?x))
  :effect (and (b0 ?x) (b1 ?x) (b2 ?x) (r2 ?x ?x)))
 ; pick-place-gm1-r1-leaf1: execute with g=-1 r=1; stands for offsets (g=-1,r=1)
 ;   support=273 p=0.8498 lifted effects=0
 ;   other outcomes: 0.070:{(r0 ?x ?y) (r2 ?x ?y) (r3 ?x ?y)}, 0.040:{(b0 ?x) (r0 ?x ?y) (not (r1 ?x ?y)) (r2 ?x ?x) (r2 ?x ?y) (r3 ?x ?y)}, 0.015:{(b0 ?x) (b0 ?y) (b1 ?x) (b2 ?x) (r0 ?x ?y) (r2 ?x ?x) (r2 ?x ?y) (r2 ?y ?y) (r3 ?x ?y)} ...
 (:action pick-place-gm1-r1-leaf1
  :parameters ( ?x - block ?y - block)
  :precondition (and (not (= ?x ?y)) (not (r0 ?x ?x)) (not (r2 ?x ?y)))
  :effect (and (b0 ?x) (b1 ?x) (b2 ?x) (r0 ?x ?y) (r2 ?x ?x) (r2 ?x ?y) (r3 ?x ?y)))
 ; pick-place-g0-rm1-leaf1: execute with g=0 r=-1; stands for offsets (g=0,r=-1)
 ;   support=791 p=0.7724 lifted effects=0
 ;   other outcomes: 0.119:{-}, 0.030:{(b2 ?y) (r2 ?y ?y)}, 0.025:{(not (b0 ?x)) (not (b1 ?x))} ...
 (:action pick-place-g0-rm1-leaf1
  :parameters ( ?x - block ?y - block)
  :precondition (and (not (= ?x ?y)) (b1 ?x) (r0 ?x ?x) (not (r2 ?y ?y)))
  :effect (and (not (b0 ?x)) (not (b1 ?x)) (not (r0 ?x ?y)) (r1 ?x ?y) (not (r3 ?x ?y))))
 ; pick-place-g0-rm1-leaf2: execute with g=0 r=-1; stands for offsets (g=0,r=-1)
 ;   support=786 p=0.5344 lifted effects=0
 ;   other outcomes: 0.067:{(not (b0 ?x)) (b3 ?x) (r1 ?x ?y) (r2 ?x ?x)}, 0.060:{(b0 ?x) (b1 ?x) (b2 ?x) (b3 ?x) (r1 ?x ?y) (r2 ?x ?x)}, 0.047:{(not (b0 ?x)) (not (b1 ?x)) (not (b2 ?x)) (r1 ?x ?y)} ...
 (:action pick-place-g0-rm1-leaf2
  :parameters ( ?x - block ?y - block)
  :precondition (and (not (= ?x ?y)) (b3 ?y) (not (r0 ?x ?x)) (not (r1 ?x ?y)) (not (r1 ?y ?x)))
  :effect (and (b3 ?x) (r1 ?x ?y) (r2 ?x ?x)))
 ; pick-place-g0-rm1-leaf3: execute with g=0 r=-1; stands for offsets (g=0,r=-1)
 ;   support=203 p=0.5419 lifted effects=0
 ;   other outcomes: 0.138:{-}, 0.039:{(b1 ?x) (b2 ?x) (b3 ?x) (r2 ?x ?x)}, 0.034:{-} ...
 (:action pick-place-g0-rm1-leaf3
  :parameters ( ?x - block ?y - block)
  :precondition (and (not (= ?x ?y)) (not (b1 ?x)) (not (r0 ?x ?x)) (r1 ?x ?y) (not (r1 ?y ?x)) (r3 ?x ?y))
  :effect (and (b0 ?x) (b1 ?x) (b2 ?x) (b3 ?x) (r2 ?x ?x)))
)
