; Domain learned by symbolic.operators from binarised Relational DeepSym symbols.
; 4 object-symbol bits, 4 relation heads, 65 operators.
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
 ; pick-place-g0-r1-leaf1-ctx1: execute with g=0 r=1; stands for offsets (g=0,r=1) (g=0,r=-1) (g=1,r=0)
 ;   support=1252 p=0.8371 lifted effects=2
 ;   other outcomes: 0.047:{-}, 0.046:{(r0 ?x ?y) (not (r1 ?x ?y)) (not (r3 ?x ?y))}, 0.042:{-} ...
 (:action pick-place-g0-r1-leaf1-ctx1
  :parameters ( ?x - block ?y - block)
  :precondition (and (not (= ?x ?y)) (b0 ?x) (not (b0 ?y)) (not (r0 ?x ?y)) (not (r1 ?x ?x)) (r1 ?y ?y) (not (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r0 ?z ?x)))) (not (exists (?z - block)
 (and (not (= ?z ?y)) (r0 ?z ?y)))))
  :effect (and (r0 ?x ?y) (not (r3 ?x ?y))(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (not (r0 ?y ?z)) (not (r1 ?x ?z)) (not (r3 ?x ?z)) (r3 ?z ?y)) (not (r0 ?x ?z))))(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (not (r0 ?y ?z)) (not (r1 ?x ?z)) (not (r3 ?x ?z)) (r3 ?z ?y)) (r1 ?x ?z)))(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (not (r0 ?y ?z)) (not (r1 ?x ?z)) (not (r3 ?x ?z)) (r3 ?z ?y)) (r3 ?x ?z)))(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (r0 ?x ?z) (not (r0 ?z ?y)) (r1 ?x ?z) (not (r3 ?x ?z))) (not (r0 ?x ?z))))(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (r0 ?x ?z) (not (r0 ?z ?y)) (r1 ?x ?z) (not (r3 ?x ?z))) (r3 ?x ?z)))))
 ; pick-place-g0-r1-leaf1-ctx2: execute with g=0 r=1; stands for offsets (g=0,r=1) (g=0,r=-1) (g=1,r=0)
 ;   support=51 p=0.8371 lifted effects=2
 ;   other outcomes: 0.047:{-}, 0.046:{(r0 ?x ?y) (not (r1 ?x ?y)) (not (r3 ?x ?y))}, 0.042:{-} ...
 (:action pick-place-g0-r1-leaf1-ctx2
  :parameters ( ?x - block ?y - block)
  :precondition (and (not (= ?x ?y)) (b0 ?x) (b0 ?y) (not (r0 ?x ?y)) (not (r1 ?x ?x)) (r1 ?y ?y) (not (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r0 ?z ?x)))) (not (exists (?z - block)
 (and (not (= ?z ?y)) (r0 ?z ?y)))))
  :effect (and (r0 ?x ?y) (not (r3 ?x ?y))(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (not (r0 ?y ?z)) (not (r1 ?x ?z)) (not (r3 ?x ?z)) (r3 ?z ?y)) (not (r0 ?x ?z))))(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (not (r0 ?y ?z)) (not (r1 ?x ?z)) (not (r3 ?x ?z)) (r3 ?z ?y)) (r1 ?x ?z)))(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (not (r0 ?y ?z)) (not (r1 ?x ?z)) (not (r3 ?x ?z)) (r3 ?z ?y)) (r3 ?x ?z)))(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (r0 ?x ?z) (not (r0 ?z ?y)) (r1 ?x ?z) (not (r3 ?x ?z))) (not (r0 ?x ?z))))(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (r0 ?x ?z) (not (r0 ?z ?y)) (r1 ?x ?z) (not (r3 ?x ?z))) (r3 ?x ?z)))))
 ; pick-place-g0-r1-leaf1-ctx3: execute with g=0 r=1; stands for offsets (g=0,r=1) (g=0,r=-1) (g=1,r=0)
 ;   support=146 p=0.8371 lifted effects=2
 ;   other outcomes: 0.047:{-}, 0.046:{(r0 ?x ?y) (not (r1 ?x ?y)) (not (r3 ?x ?y))}, 0.042:{-} ...
 (:action pick-place-g0-r1-leaf1-ctx3
  :parameters ( ?x - block ?y - block)
  :precondition (and (not (= ?x ?y)) (b0 ?x) (not (r0 ?x ?y)) (not (r1 ?x ?x)) (r1 ?y ?y) (not (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r0 ?z ?x)))) (exists (?z - block)
 (and (not (= ?z ?y)) (r0 ?z ?y))))
  :effect (and (r0 ?x ?y) (not (r3 ?x ?y))(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (not (r0 ?y ?z)) (not (r1 ?x ?z)) (not (r3 ?x ?z)) (r3 ?z ?y)) (not (r0 ?x ?z))))(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (not (r0 ?y ?z)) (not (r1 ?x ?z)) (not (r3 ?x ?z)) (r3 ?z ?y)) (r1 ?x ?z)))(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (not (r0 ?y ?z)) (not (r1 ?x ?z)) (not (r3 ?x ?z)) (r3 ?z ?y)) (r3 ?x ?z)))(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (r0 ?x ?z) (not (r0 ?z ?y)) (r1 ?x ?z) (not (r3 ?x ?z))) (not (r0 ?x ?z))))(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (r0 ?x ?z) (not (r0 ?z ?y)) (r1 ?x ?z) (not (r3 ?x ?z))) (r3 ?x ?z)))))
 ; pick-place-g0-r1-leaf1-ctx4: execute with g=0 r=1; stands for offsets (g=0,r=1) (g=0,r=-1) (g=1,r=0)
 ;   support=87 p=0.8371 lifted effects=2
 ;   other outcomes: 0.047:{-}, 0.046:{(r0 ?x ?y) (not (r1 ?x ?y)) (not (r3 ?x ?y))}, 0.042:{-} ...
 (:action pick-place-g0-r1-leaf1-ctx4
  :parameters ( ?x - block ?y - block)
  :precondition (and (not (= ?x ?y)) (b0 ?x) (not (r0 ?x ?y)) (not (r1 ?x ?x)) (r1 ?y ?y) (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r0 ?z ?x))) (not (exists (?z - block)
 (and (not (= ?z ?y)) (r1 ?z ?x)))))
  :effect (and (r0 ?x ?y) (not (r3 ?x ?y))(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (not (r0 ?y ?z)) (not (r1 ?x ?z)) (not (r3 ?x ?z)) (r3 ?z ?y)) (not (r0 ?x ?z))))(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (not (r0 ?y ?z)) (not (r1 ?x ?z)) (not (r3 ?x ?z)) (r3 ?z ?y)) (r1 ?x ?z)))(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (not (r0 ?y ?z)) (not (r1 ?x ?z)) (not (r3 ?x ?z)) (r3 ?z ?y)) (r3 ?x ?z)))(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (r0 ?x ?z) (not (r0 ?z ?y)) (r1 ?x ?z) (not (r3 ?x ?z))) (not (r0 ?x ?z))))(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (r0 ?x ?z) (not (r0 ?z ?y)) (r1 ?x ?z) (not (r3 ?x ?z))) (r3 ?x ?z)))))
 ; pick-place-g0-r1-leaf1-ctx5: execute with g=0 r=1; stands for offsets (g=0,r=1) (g=0,r=-1) (g=1,r=0)
 ;   support=164 p=0.8371 lifted effects=2
 ;   other outcomes: 0.047:{-}, 0.046:{(r0 ?x ?y) (not (r1 ?x ?y)) (not (r3 ?x ?y))}, 0.042:{-} ...
 (:action pick-place-g0-r1-leaf1-ctx5
  :parameters ( ?x - block ?y - block)
  :precondition (and (not (= ?x ?y)) (b0 ?x) (not (r0 ?x ?y)) (not (r1 ?x ?x)) (r1 ?y ?y) (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r0 ?z ?x))) (exists (?z - block)
 (and (not (= ?z ?y)) (r1 ?z ?x))))
  :effect (and (r0 ?x ?y) (not (r3 ?x ?y))(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (not (r0 ?y ?z)) (not (r1 ?x ?z)) (not (r3 ?x ?z)) (r3 ?z ?y)) (not (r0 ?x ?z))))(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (not (r0 ?y ?z)) (not (r1 ?x ?z)) (not (r3 ?x ?z)) (r3 ?z ?y)) (r1 ?x ?z)))(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (not (r0 ?y ?z)) (not (r1 ?x ?z)) (not (r3 ?x ?z)) (r3 ?z ?y)) (r3 ?x ?z)))(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (r0 ?x ?z) (not (r0 ?z ?y)) (r1 ?x ?z) (not (r3 ?x ?z))) (not (r0 ?x ?z))))(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (r0 ?x ?z) (not (r0 ?z ?y)) (r1 ?x ?z) (not (r3 ?x ?z))) (r3 ?x ?z)))))
 ; pick-place-g0-r1-leaf2-ctx1: execute with g=0 r=1; stands for offsets (g=0,r=1) (g=0,r=-1) (g=1,r=0)
 ;   support=335 p=0.7337 lifted effects=2
 ;   other outcomes: 0.092:{(r0 ?x ?y) (not (r3 ?x ?y))}, 0.057:{-}, 0.048:{-} ...
 (:action pick-place-g0-r1-leaf2-ctx1
  :parameters ( ?x - block ?y - block)
  :precondition (and (not (= ?x ?y)) (b0 ?x) (not (r0 ?y ?x)) (not (r1 ?y ?y)) (r3 ?x ?y) (not (exists (?z - block)
 (and (not (= ?z ?y)) (r0 ?y ?z)))) (not (exists (?z - block)
 (and (not (= ?z ?x)) (r0 ?z ?x)))) (not (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r0 ?z ?y)))) (not (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r1 ?x ?z)))))
  :effect (and (r0 ?x ?y) (not (r1 ?x ?y)) (not (r3 ?x ?y))(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (not (r0 ?y ?z)) (not (r1 ?x ?z)) (not (r3 ?x ?z)) (r3 ?z ?y)) (not (r0 ?x ?z))))(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (not (r0 ?y ?z)) (not (r1 ?x ?z)) (not (r3 ?x ?z)) (r3 ?z ?y)) (r1 ?x ?z)))(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (not (r0 ?y ?z)) (not (r1 ?x ?z)) (not (r3 ?x ?z)) (r3 ?z ?y)) (r3 ?x ?z)))(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (r0 ?x ?z) (not (r0 ?z ?y)) (r1 ?x ?z) (not (r3 ?x ?z))) (not (r0 ?x ?z))))(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (r0 ?x ?z) (not (r0 ?z ?y)) (r1 ?x ?z) (not (r3 ?x ?z))) (r3 ?x ?z)))))
 ; pick-place-g0-r1-leaf2-ctx2: execute with g=0 r=1; stands for offsets (g=0,r=1) (g=0,r=-1) (g=1,r=0)
 ;   support=572 p=0.7337 lifted effects=2
 ;   other outcomes: 0.092:{(r0 ?x ?y) (not (r3 ?x ?y))}, 0.057:{-}, 0.048:{-} ...
 (:action pick-place-g0-r1-leaf2-ctx2
  :parameters ( ?x - block ?y - block)
  :precondition (and (not (= ?x ?y)) (b0 ?x) (not (r0 ?y ?x)) (not (r1 ?y ?y)) (r3 ?x ?y) (not (exists (?z - block)
 (and (not (= ?z ?y)) (r0 ?y ?z)))) (not (exists (?z - block)
 (and (not (= ?z ?x)) (r0 ?z ?x)))) (not (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r0 ?z ?y)))) (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r1 ?x ?z))))
  :effect (and (r0 ?x ?y) (not (r1 ?x ?y)) (not (r3 ?x ?y))(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (not (r0 ?y ?z)) (not (r1 ?x ?z)) (not (r3 ?x ?z)) (r3 ?z ?y)) (not (r0 ?x ?z))))(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (not (r0 ?y ?z)) (not (r1 ?x ?z)) (not (r3 ?x ?z)) (r3 ?z ?y)) (r1 ?x ?z)))(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (not (r0 ?y ?z)) (not (r1 ?x ?z)) (not (r3 ?x ?z)) (r3 ?z ?y)) (r3 ?x ?z)))(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (r0 ?x ?z) (not (r0 ?z ?y)) (r1 ?x ?z) (not (r3 ?x ?z))) (not (r0 ?x ?z))))(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (r0 ?x ?z) (not (r0 ?z ?y)) (r1 ?x ?z) (not (r3 ?x ?z))) (r3 ?x ?z)))))
 ; pick-place-g0-r1-leaf2-ctx3: execute with g=0 r=1; stands for offsets (g=0,r=1) (g=0,r=-1) (g=1,r=0)
 ;   support=155 p=0.7337 lifted effects=2
 ;   other outcomes: 0.092:{(r0 ?x ?y) (not (r3 ?x ?y))}, 0.057:{-}, 0.048:{-} ...
 (:action pick-place-g0-r1-leaf2-ctx3
  :parameters ( ?x - block ?y - block)
  :precondition (and (not (= ?x ?y)) (b0 ?x) (not (r0 ?y ?x)) (not (r1 ?y ?y)) (r3 ?x ?y) (not (exists (?z - block)
 (and (not (= ?z ?y)) (r0 ?y ?z)))) (exists (?z - block)
 (and (not (= ?z ?x)) (r0 ?z ?x))) (not (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r0 ?z ?y)))))
  :effect (and (r0 ?x ?y) (not (r1 ?x ?y)) (not (r3 ?x ?y))(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (not (r0 ?y ?z)) (not (r1 ?x ?z)) (not (r3 ?x ?z)) (r3 ?z ?y)) (not (r0 ?x ?z))))(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (not (r0 ?y ?z)) (not (r1 ?x ?z)) (not (r3 ?x ?z)) (r3 ?z ?y)) (r1 ?x ?z)))(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (not (r0 ?y ?z)) (not (r1 ?x ?z)) (not (r3 ?x ?z)) (r3 ?z ?y)) (r3 ?x ?z)))(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (r0 ?x ?z) (not (r0 ?z ?y)) (r1 ?x ?z) (not (r3 ?x ?z))) (not (r0 ?x ?z))))(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (r0 ?x ?z) (not (r0 ?z ?y)) (r1 ?x ?z) (not (r3 ?x ?z))) (r3 ?x ?z)))))
 ; pick-place-g0-r1-leaf2-ctx4: execute with g=0 r=1; stands for offsets (g=0,r=1) (g=0,r=-1) (g=1,r=0)
 ;   support=361 p=0.7337 lifted effects=2
 ;   other outcomes: 0.092:{(r0 ?x ?y) (not (r3 ?x ?y))}, 0.057:{-}, 0.048:{-} ...
 (:action pick-place-g0-r1-leaf2-ctx4
  :parameters ( ?x - block ?y - block)
  :precondition (and (not (= ?x ?y)) (b0 ?x) (not (r0 ?y ?x)) (not (r1 ?y ?y)) (r3 ?x ?y) (exists (?z - block)
 (and (not (= ?z ?y)) (r0 ?y ?z))) (not (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r0 ?z ?y)))))
  :effect (and (r0 ?x ?y) (not (r1 ?x ?y)) (not (r3 ?x ?y))(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (not (r0 ?y ?z)) (not (r1 ?x ?z)) (not (r3 ?x ?z)) (r3 ?z ?y)) (not (r0 ?x ?z))))(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (not (r0 ?y ?z)) (not (r1 ?x ?z)) (not (r3 ?x ?z)) (r3 ?z ?y)) (r1 ?x ?z)))(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (not (r0 ?y ?z)) (not (r1 ?x ?z)) (not (r3 ?x ?z)) (r3 ?z ?y)) (r3 ?x ?z)))(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (r0 ?x ?z) (not (r0 ?z ?y)) (r1 ?x ?z) (not (r3 ?x ?z))) (not (r0 ?x ?z))))(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (r0 ?x ?z) (not (r0 ?z ?y)) (r1 ?x ?z) (not (r3 ?x ?z))) (r3 ?x ?z)))))
 ; pick-place-g0-r1-leaf3-ctx1: execute with g=0 r=1; stands for offsets (g=0,r=1) (g=0,r=-1) (g=1,r=0)
 ;   support=53 p=0.5901 lifted effects=2
 ;   other outcomes: 0.321:{-}, 0.068:{(not (r0 ?x ?y)) (r1 ?x ?y) (r3 ?x ?y)}, 0.017:{-} ...
 (:action pick-place-g0-r1-leaf3-ctx1
  :parameters ( ?x - block ?y - block)
  :precondition (and (not (= ?x ?y)) (not (b0 ?x)) (not (b0 ?y)) (not (r1 ?x ?x)) (not (r1 ?x ?y)) (not (r1 ?y ?y)) (not (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r0 ?z ?y)))))
  :effect (and (not (r0 ?x ?y)) (r1 ?x ?x) (r1 ?x ?y) (r3 ?x ?y)(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (not (r0 ?y ?z)) (not (r1 ?x ?z)) (not (r3 ?x ?z)) (r3 ?z ?y)) (not (r0 ?x ?z))))(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (not (r0 ?y ?z)) (not (r1 ?x ?z)) (not (r3 ?x ?z)) (r3 ?z ?y)) (r1 ?x ?z)))(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (not (r0 ?y ?z)) (not (r1 ?x ?z)) (not (r3 ?x ?z)) (r3 ?z ?y)) (r3 ?x ?z)))(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (r0 ?x ?z) (not (r0 ?z ?y)) (r1 ?x ?z) (not (r3 ?x ?z))) (not (r0 ?x ?z))))(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (r0 ?x ?z) (not (r0 ?z ?y)) (r1 ?x ?z) (not (r3 ?x ?z))) (r3 ?x ?z)))))
 ; pick-place-g0-r1-leaf3-ctx2: execute with g=0 r=1; stands for offsets (g=0,r=1) (g=0,r=-1) (g=1,r=0)
 ;   support=254 p=0.5901 lifted effects=2
 ;   other outcomes: 0.321:{-}, 0.068:{(not (r0 ?x ?y)) (r1 ?x ?y) (r3 ?x ?y)}, 0.017:{-} ...
 (:action pick-place-g0-r1-leaf3-ctx2
  :parameters ( ?x - block ?y - block)
  :precondition (and (not (= ?x ?y)) (not (b0 ?x)) (not (b0 ?y)) (not (r1 ?x ?x)) (not (r1 ?x ?y)) (r1 ?y ?y) (not (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r0 ?z ?y)))) (not (exists (?z - block)
 (and (not (= ?z ?y)) (r1 ?z ?x)))))
  :effect (and (not (r0 ?x ?y)) (r1 ?x ?x) (r1 ?x ?y) (r3 ?x ?y)(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (not (r0 ?y ?z)) (not (r1 ?x ?z)) (not (r3 ?x ?z)) (r3 ?z ?y)) (not (r0 ?x ?z))))(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (not (r0 ?y ?z)) (not (r1 ?x ?z)) (not (r3 ?x ?z)) (r3 ?z ?y)) (r1 ?x ?z)))(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (not (r0 ?y ?z)) (not (r1 ?x ?z)) (not (r3 ?x ?z)) (r3 ?z ?y)) (r3 ?x ?z)))(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (r0 ?x ?z) (not (r0 ?z ?y)) (r1 ?x ?z) (not (r3 ?x ?z))) (not (r0 ?x ?z))))(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (r0 ?x ?z) (not (r0 ?z ?y)) (r1 ?x ?z) (not (r3 ?x ?z))) (r3 ?x ?z)))))
 ; pick-place-g0-r1-leaf3-ctx3: execute with g=0 r=1; stands for offsets (g=0,r=1) (g=0,r=-1) (g=1,r=0)
 ;   support=101 p=0.5901 lifted effects=2
 ;   other outcomes: 0.321:{-}, 0.068:{(not (r0 ?x ?y)) (r1 ?x ?y) (r3 ?x ?y)}, 0.017:{-} ...
 (:action pick-place-g0-r1-leaf3-ctx3
  :parameters ( ?x - block ?y - block)
  :precondition (and (not (= ?x ?y)) (not (b0 ?x)) (not (b0 ?y)) (not (r1 ?x ?x)) (not (r1 ?x ?y)) (r1 ?y ?y) (not (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r0 ?z ?y)))) (exists (?z - block)
 (and (not (= ?z ?y)) (r1 ?z ?x))))
  :effect (and (not (r0 ?x ?y)) (r1 ?x ?x) (r1 ?x ?y) (r3 ?x ?y)(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (not (r0 ?y ?z)) (not (r1 ?x ?z)) (not (r3 ?x ?z)) (r3 ?z ?y)) (not (r0 ?x ?z))))(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (not (r0 ?y ?z)) (not (r1 ?x ?z)) (not (r3 ?x ?z)) (r3 ?z ?y)) (r1 ?x ?z)))(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (not (r0 ?y ?z)) (not (r1 ?x ?z)) (not (r3 ?x ?z)) (r3 ?z ?y)) (r3 ?x ?z)))(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (r0 ?x ?z) (not (r0 ?z ?y)) (r1 ?x ?z) (not (r3 ?x ?z))) (not (r0 ?x ?z))))(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (r0 ?x ?z) (not (r0 ?z ?y)) (r1 ?x ?z) (not (r3 ?x ?z))) (r3 ?x ?z)))))
 ; pick-place-g0-r1-leaf3-ctx4: execute with g=0 r=1; stands for offsets (g=0,r=1) (g=0,r=-1) (g=1,r=0)
 ;   support=75 p=0.5901 lifted effects=2
 ;   other outcomes: 0.321:{-}, 0.068:{(not (r0 ?x ?y)) (r1 ?x ?y) (r3 ?x ?y)}, 0.017:{-} ...
 (:action pick-place-g0-r1-leaf3-ctx4
  :parameters ( ?x - block ?y - block)
  :precondition (and (not (= ?x ?y)) (not (b0 ?x)) (not (b0 ?y)) (not (r1 ?x ?x)) (not (r1 ?x ?y)) (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r0 ?z ?y))))
  :effect (and (not (r0 ?x ?y)) (r1 ?x ?x) (r1 ?x ?y) (r3 ?x ?y)(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (not (r0 ?y ?z)) (not (r1 ?x ?z)) (not (r3 ?x ?z)) (r3 ?z ?y)) (not (r0 ?x ?z))))(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (not (r0 ?y ?z)) (not (r1 ?x ?z)) (not (r3 ?x ?z)) (r3 ?z ?y)) (r1 ?x ?z)))(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (not (r0 ?y ?z)) (not (r1 ?x ?z)) (not (r3 ?x ?z)) (r3 ?z ?y)) (r3 ?x ?z)))(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (r0 ?x ?z) (not (r0 ?z ?y)) (r1 ?x ?z) (not (r3 ?x ?z))) (not (r0 ?x ?z))))(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (r0 ?x ?z) (not (r0 ?z ?y)) (r1 ?x ?z) (not (r3 ?x ?z))) (r3 ?x ?z)))))
 ; pick-place-g0-r1-leaf4-ctx1: execute with g=0 r=1; stands for offsets (g=0,r=1) (g=0,r=-1) (g=1,r=0)
 ;   support=141 p=0.9370 lifted effects=2
 ;   other outcomes: 0.038:{-}, 0.017:{-}, 0.004:{(not (r0 ?x ?y)) (r1 ?x ?x) (r1 ?x ?y) (r3 ?x ?y)} ...
 (:action pick-place-g0-r1-leaf4-ctx1
  :parameters ( ?x - block ?y - block)
  :precondition (and (not (= ?x ?y)) (b0 ?x) (r0 ?x ?y) (not (r1 ?x ?y)) (r1 ?y ?y) (not (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r2 ?z ?x)))))
  :effect (and (r1 ?x ?y)(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (not (r0 ?y ?z)) (not (r1 ?x ?z)) (not (r3 ?x ?z)) (r3 ?z ?y)) (not (r0 ?x ?z))))(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (not (r0 ?y ?z)) (not (r1 ?x ?z)) (not (r3 ?x ?z)) (r3 ?z ?y)) (r1 ?x ?z)))(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (not (r0 ?y ?z)) (not (r1 ?x ?z)) (not (r3 ?x ?z)) (r3 ?z ?y)) (r3 ?x ?z)))(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (r0 ?x ?z) (not (r0 ?z ?y)) (r1 ?x ?z) (not (r3 ?x ?z))) (not (r0 ?x ?z))))(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (r0 ?x ?z) (not (r0 ?z ?y)) (r1 ?x ?z) (not (r3 ?x ?z))) (r3 ?x ?z)))))
 ; pick-place-g0-r1-leaf4-ctx2: execute with g=0 r=1; stands for offsets (g=0,r=1) (g=0,r=-1) (g=1,r=0)
 ;   support=97 p=0.9370 lifted effects=2
 ;   other outcomes: 0.038:{-}, 0.017:{-}, 0.004:{(not (r0 ?x ?y)) (r1 ?x ?x) (r1 ?x ?y) (r3 ?x ?y)} ...
 (:action pick-place-g0-r1-leaf4-ctx2
  :parameters ( ?x - block ?y - block)
  :precondition (and (not (= ?x ?y)) (b0 ?x) (r0 ?x ?y) (not (r1 ?x ?y)) (r1 ?y ?y) (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r2 ?z ?x))))
  :effect (and (r1 ?x ?y)(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (not (r0 ?y ?z)) (not (r1 ?x ?z)) (not (r3 ?x ?z)) (r3 ?z ?y)) (not (r0 ?x ?z))))(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (not (r0 ?y ?z)) (not (r1 ?x ?z)) (not (r3 ?x ?z)) (r3 ?z ?y)) (r1 ?x ?z)))(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (not (r0 ?y ?z)) (not (r1 ?x ?z)) (not (r3 ?x ?z)) (r3 ?z ?y)) (r3 ?x ?z)))(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (r0 ?x ?z) (not (r0 ?z ?y)) (r1 ?x ?z) (not (r3 ?x ?z))) (not (r0 ?x ?z))))(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (r0 ?x ?z) (not (r0 ?z ?y)) (r1 ?x ?z) (not (r3 ?x ?z))) (r3 ?x ?z)))))
 ; pick-place-g0-r1-leaf5-ctx1: execute with g=0 r=1; stands for offsets (g=0,r=1) (g=0,r=-1) (g=1,r=0)
 ;   support=68 p=0.5174 lifted effects=2
 ;   other outcomes: 0.134:{-}, 0.129:{(not (r3 ?x ?y))}, 0.090:{(r0 ?x ?y) (not (r1 ?x ?y)) (not (r3 ?x ?y))} ...
 (:action pick-place-g0-r1-leaf5-ctx1
  :parameters ( ?x - block ?y - block)
  :precondition (and (not (= ?x ?y)) (b0 ?x) (not (r0 ?y ?x)) (not (r1 ?y ?y)) (r3 ?x ?y) (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r0 ?z ?y))) (not (exists (?z - block)
 (and (not (= ?z ?x)) (r1 ?z ?y)))))
  :effect (and (r0 ?x ?y) (not (r3 ?x ?y))(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (not (r0 ?y ?z)) (not (r1 ?x ?z)) (not (r3 ?x ?z)) (r3 ?z ?y)) (not (r0 ?x ?z))))(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (not (r0 ?y ?z)) (not (r1 ?x ?z)) (not (r3 ?x ?z)) (r3 ?z ?y)) (r1 ?x ?z)))(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (not (r0 ?y ?z)) (not (r1 ?x ?z)) (not (r3 ?x ?z)) (r3 ?z ?y)) (r3 ?x ?z)))(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (r0 ?x ?z) (not (r0 ?z ?y)) (r1 ?x ?z) (not (r3 ?x ?z))) (not (r0 ?x ?z))))(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (r0 ?x ?z) (not (r0 ?z ?y)) (r1 ?x ?z) (not (r3 ?x ?z))) (r3 ?x ?z)))))
 ; pick-place-g0-r1-leaf5-ctx2: execute with g=0 r=1; stands for offsets (g=0,r=1) (g=0,r=-1) (g=1,r=0)
 ;   support=133 p=0.5174 lifted effects=2
 ;   other outcomes: 0.134:{-}, 0.129:{(not (r3 ?x ?y))}, 0.090:{(r0 ?x ?y) (not (r1 ?x ?y)) (not (r3 ?x ?y))} ...
 (:action pick-place-g0-r1-leaf5-ctx2
  :parameters ( ?x - block ?y - block)
  :precondition (and (not (= ?x ?y)) (b0 ?x) (not (r0 ?y ?x)) (not (r1 ?y ?y)) (r3 ?x ?y) (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r0 ?z ?y))) (exists (?z - block)
 (and (not (= ?z ?x)) (r1 ?z ?y))))
  :effect (and (r0 ?x ?y) (not (r3 ?x ?y))(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (not (r0 ?y ?z)) (not (r1 ?x ?z)) (not (r3 ?x ?z)) (r3 ?z ?y)) (not (r0 ?x ?z))))(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (not (r0 ?y ?z)) (not (r1 ?x ?z)) (not (r3 ?x ?z)) (r3 ?z ?y)) (r1 ?x ?z)))(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (not (r0 ?y ?z)) (not (r1 ?x ?z)) (not (r3 ?x ?z)) (r3 ?z ?y)) (r3 ?x ?z)))(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (r0 ?x ?z) (not (r0 ?z ?y)) (r1 ?x ?z) (not (r3 ?x ?z))) (not (r0 ?x ?z))))(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (r0 ?x ?z) (not (r0 ?z ?y)) (r1 ?x ?z) (not (r3 ?x ?z))) (r3 ?x ?z)))))
 ; pick-place-g0-r0-leaf1-ctx1: execute with g=0 r=0; stands for offsets (g=0,r=0)
 ;   support=1055 p=0.7324 lifted effects=1
 ;   other outcomes: 0.118:{-}, 0.065:{(r0 ?x ?y) (not (r1 ?x ?x)) (not (r3 ?x ?y))}, 0.035:{(not (r1 ?x ?x))} ...
 (:action pick-place-g0-r0-leaf1-ctx1
  :parameters ( ?x - block ?y - block)
  :precondition (and (not (= ?x ?y)) (not (b0 ?x)) (not (r0 ?y ?x)) (r1 ?x ?x) (not (exists (?z - block)
 (and (not (= ?z ?x)) (r0 ?z ?x)))) (not (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r0 ?z ?y)))))
  :effect (and (r0 ?x ?y) (not (r1 ?x ?x)) (not (r1 ?x ?y)) (not (r3 ?x ?y))(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (not (r0 ?z ?x)) (r3 ?x ?z) (not (r3 ?y ?z))) (r0 ?x ?z)))(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (not (r0 ?z ?x)) (r3 ?x ?z) (not (r3 ?y ?z))) (not (r3 ?x ?z))))))
 ; pick-place-g0-r0-leaf1-ctx2: execute with g=0 r=0; stands for offsets (g=0,r=0)
 ;   support=84 p=0.7324 lifted effects=1
 ;   other outcomes: 0.118:{-}, 0.065:{(r0 ?x ?y) (not (r1 ?x ?x)) (not (r3 ?x ?y))}, 0.035:{(not (r1 ?x ?x))} ...
 (:action pick-place-g0-r0-leaf1-ctx2
  :parameters ( ?x - block ?y - block)
  :precondition (and (not (= ?x ?y)) (b0 ?x) (not (r0 ?y ?x)) (r1 ?x ?x) (not (exists (?z - block)
 (and (not (= ?z ?x)) (r0 ?z ?x)))) (not (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r0 ?z ?y)))))
  :effect (and (r0 ?x ?y) (not (r1 ?x ?x)) (not (r1 ?x ?y)) (not (r3 ?x ?y))(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (not (r0 ?z ?x)) (r3 ?x ?z) (not (r3 ?y ?z))) (r0 ?x ?z)))(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (not (r0 ?z ?x)) (r3 ?x ?z) (not (r3 ?y ?z))) (not (r3 ?x ?z))))))
 ; pick-place-g0-r0-leaf1-ctx3: execute with g=0 r=0; stands for offsets (g=0,r=0)
 ;   support=158 p=0.7324 lifted effects=1
 ;   other outcomes: 0.118:{-}, 0.065:{(r0 ?x ?y) (not (r1 ?x ?x)) (not (r3 ?x ?y))}, 0.035:{(not (r1 ?x ?x))} ...
 (:action pick-place-g0-r0-leaf1-ctx3
  :parameters ( ?x - block ?y - block)
  :precondition (and (not (= ?x ?y)) (not (r0 ?y ?x)) (r1 ?x ?x) (not (exists (?z - block)
 (and (not (= ?z ?x)) (r0 ?z ?x)))) (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r0 ?z ?y))))
  :effect (and (r0 ?x ?y) (not (r1 ?x ?x)) (not (r1 ?x ?y)) (not (r3 ?x ?y))(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (not (r0 ?z ?x)) (r3 ?x ?z) (not (r3 ?y ?z))) (r0 ?x ?z)))(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (not (r0 ?z ?x)) (r3 ?x ?z) (not (r3 ?y ?z))) (not (r3 ?x ?z))))))
 ; pick-place-g0-r0-leaf1-ctx4: execute with g=0 r=0; stands for offsets (g=0,r=0)
 ;   support=168 p=0.7324 lifted effects=1
 ;   other outcomes: 0.118:{-}, 0.065:{(r0 ?x ?y) (not (r1 ?x ?x)) (not (r3 ?x ?y))}, 0.035:{(not (r1 ?x ?x))} ...
 (:action pick-place-g0-r0-leaf1-ctx4
  :parameters ( ?x - block ?y - block)
  :precondition (and (not (= ?x ?y)) (not (r0 ?y ?x)) (r1 ?x ?x) (exists (?z - block)
 (and (not (= ?z ?x)) (r0 ?z ?x))))
  :effect (and (r0 ?x ?y) (not (r1 ?x ?x)) (not (r1 ?x ?y)) (not (r3 ?x ?y))(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (not (r0 ?z ?x)) (r3 ?x ?z) (not (r3 ?y ?z))) (r0 ?x ?z)))(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (not (r0 ?z ?x)) (r3 ?x ?z) (not (r3 ?y ?z))) (not (r3 ?x ?z))))))
 ; pick-place-g0-r0-leaf2-ctx1: execute with g=0 r=0; stands for offsets (g=0,r=0)
 ;   support=728 p=0.7414 lifted effects=1
 ;   other outcomes: 0.144:{(r0 ?x ?y) (not (r3 ?x ?y))}, 0.037:{-}, 0.031:{-} ...
 (:action pick-place-g0-r0-leaf2-ctx1
  :parameters ( ?x - block ?y - block)
  :precondition (and (not (= ?x ?y)) (not (r0 ?x ?y)) (not (r0 ?y ?x)) (not (r1 ?x ?x)) (not (exists (?z - block)
 (and (not (= ?z ?x)) (r0 ?x ?z)))) (not (exists (?z - block)
 (and (not (= ?z ?x)) (r0 ?z ?x)))) (not (exists (?z - block)
 (and (not (= ?z ?y)) (r0 ?z ?y)))))
  :effect (and (r0 ?x ?y) (not (r1 ?x ?y)) (not (r3 ?x ?y))(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (not (r0 ?z ?x)) (r3 ?x ?z) (not (r3 ?y ?z))) (r0 ?x ?z)))(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (not (r0 ?z ?x)) (r3 ?x ?z) (not (r3 ?y ?z))) (not (r3 ?x ?z))))))
 ; pick-place-g0-r0-leaf2-ctx2: execute with g=0 r=0; stands for offsets (g=0,r=0)
 ;   support=94 p=0.7414 lifted effects=1
 ;   other outcomes: 0.144:{(r0 ?x ?y) (not (r3 ?x ?y))}, 0.037:{-}, 0.031:{-} ...
 (:action pick-place-g0-r0-leaf2-ctx2
  :parameters ( ?x - block ?y - block)
  :precondition (and (not (= ?x ?y)) (not (r0 ?x ?y)) (not (r0 ?y ?x)) (not (r1 ?x ?x)) (not (exists (?z - block)
 (and (not (= ?z ?x)) (r0 ?x ?z)))) (not (exists (?z - block)
 (and (not (= ?z ?x)) (r0 ?z ?x)))) (exists (?z - block)
 (and (not (= ?z ?y)) (r0 ?z ?y))))
  :effect (and (r0 ?x ?y) (not (r1 ?x ?y)) (not (r3 ?x ?y))(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (not (r0 ?z ?x)) (r3 ?x ?z) (not (r3 ?y ?z))) (r0 ?x ?z)))(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (not (r0 ?z ?x)) (r3 ?x ?z) (not (r3 ?y ?z))) (not (r3 ?x ?z))))))
 ; pick-place-g0-r0-leaf2-ctx3: execute with g=0 r=0; stands for offsets (g=0,r=0)
 ;   support=132 p=0.7414 lifted effects=1
 ;   other outcomes: 0.144:{(r0 ?x ?y) (not (r3 ?x ?y))}, 0.037:{-}, 0.031:{-} ...
 (:action pick-place-g0-r0-leaf2-ctx3
  :parameters ( ?x - block ?y - block)
  :precondition (and (not (= ?x ?y)) (not (r0 ?x ?y)) (not (r0 ?y ?x)) (not (r1 ?x ?x)) (not (exists (?z - block)
 (and (not (= ?z ?x)) (r0 ?x ?z)))) (exists (?z - block)
 (and (not (= ?z ?x)) (r0 ?z ?x))))
  :effect (and (r0 ?x ?y) (not (r1 ?x ?y)) (not (r3 ?x ?y))(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (not (r0 ?z ?x)) (r3 ?x ?z) (not (r3 ?y ?z))) (r0 ?x ?z)))(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (not (r0 ?z ?x)) (r3 ?x ?z) (not (r3 ?y ?z))) (not (r3 ?x ?z))))))
 ; pick-place-g0-r0-leaf2-ctx4: execute with g=0 r=0; stands for offsets (g=0,r=0)
 ;   support=322 p=0.7414 lifted effects=1
 ;   other outcomes: 0.144:{(r0 ?x ?y) (not (r3 ?x ?y))}, 0.037:{-}, 0.031:{-} ...
 (:action pick-place-g0-r0-leaf2-ctx4
  :parameters ( ?x - block ?y - block)
  :precondition (and (not (= ?x ?y)) (not (r0 ?x ?y)) (not (r0 ?y ?x)) (not (r1 ?x ?x)) (exists (?z - block)
 (and (not (= ?z ?x)) (r0 ?x ?z))))
  :effect (and (r0 ?x ?y) (not (r1 ?x ?y)) (not (r3 ?x ?y))(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (not (r0 ?z ?x)) (r3 ?x ?z) (not (r3 ?y ?z))) (r0 ?x ?z)))(forall (?z - block) (when (and (not (= ?z ?x)) (not (= ?z ?y)) (not (r0 ?z ?x)) (r3 ?x ?z) (not (r3 ?y ?z))) (not (r3 ?x ?z))))))
 ; pick-place-gm1-rm1-leaf1-ctx1: execute with g=-1 r=-1; stands for offsets (g=-1,r=-1) (g=1,r=1)
 ;   support=453 p=0.7824 lifted effects=0
 ;   other outcomes: 0.139:{(r0 ?x ?y) (not (r3 ?x ?y))}, 0.030:{-}, 0.025:{-} ...
 (:action pick-place-gm1-rm1-leaf1-ctx1
  :parameters ( ?x - block ?y - block)
  :precondition (and (not (= ?x ?y)) (b0 ?x) (not (r1 ?x ?x)) (r3 ?x ?y) (r3 ?y ?x) (not (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r2 ?z ?x)))))
  :effect (and (r0 ?x ?y) (not (r1 ?x ?y)) (not (r3 ?x ?y))))
 ; pick-place-gm1-rm1-leaf1-ctx2: execute with g=-1 r=-1; stands for offsets (g=-1,r=-1) (g=1,r=1)
 ;   support=1073 p=0.7824 lifted effects=0
 ;   other outcomes: 0.139:{(r0 ?x ?y) (not (r3 ?x ?y))}, 0.030:{-}, 0.025:{-} ...
 (:action pick-place-gm1-rm1-leaf1-ctx2
  :parameters ( ?x - block ?y - block)
  :precondition (and (not (= ?x ?y)) (b0 ?x) (not (r1 ?x ?x)) (r3 ?x ?y) (r3 ?y ?x) (not (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r0 ?x ?z)))) (not (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r0 ?z ?x)))) (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r2 ?z ?x))))
  :effect (and (r0 ?x ?y) (not (r1 ?x ?y)) (not (r3 ?x ?y))))
 ; pick-place-gm1-rm1-leaf1-ctx3: execute with g=-1 r=-1; stands for offsets (g=-1,r=-1) (g=1,r=1)
 ;   support=243 p=0.7824 lifted effects=0
 ;   other outcomes: 0.139:{(r0 ?x ?y) (not (r3 ?x ?y))}, 0.030:{-}, 0.025:{-} ...
 (:action pick-place-gm1-rm1-leaf1-ctx3
  :parameters ( ?x - block ?y - block)
  :precondition (and (not (= ?x ?y)) (b0 ?x) (not (r1 ?x ?x)) (r3 ?x ?y) (r3 ?y ?x) (not (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r0 ?x ?z)))) (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r0 ?z ?x))) (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r2 ?z ?x))))
  :effect (and (r0 ?x ?y) (not (r1 ?x ?y)) (not (r3 ?x ?y))))
 ; pick-place-gm1-rm1-leaf1-ctx4: execute with g=-1 r=-1; stands for offsets (g=-1,r=-1) (g=1,r=1)
 ;   support=331 p=0.7824 lifted effects=0
 ;   other outcomes: 0.139:{(r0 ?x ?y) (not (r3 ?x ?y))}, 0.030:{-}, 0.025:{-} ...
 (:action pick-place-gm1-rm1-leaf1-ctx4
  :parameters ( ?x - block ?y - block)
  :precondition (and (not (= ?x ?y)) (b0 ?x) (not (r1 ?x ?x)) (r3 ?x ?y) (r3 ?y ?x) (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r0 ?x ?z))) (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r2 ?z ?x))))
  :effect (and (r0 ?x ?y) (not (r1 ?x ?y)) (not (r3 ?x ?y))))
 ; put-down-gm1-leaf1-ctx1: execute with g=-1 r=2; stands for offsets (g=-1,r=2) (g=1,r=2)
 ;   support=641 p=0.9840 lifted effects=3
 ;   other outcomes: 0.008:{-}, 0.007:{(r1 ?x ?x)}, 0.001:{(not (r1 ?x ?x))}
 (:action put-down-gm1-leaf1-ctx1
  :parameters ( ?x - block)
  :precondition (and (b0 ?x) (exists (?z - block)
 (and (not (= ?z ?x)) (r0 ?x ?z))) (not (exists (?z - block)
 (and (not (= ?z ?x)) (r0 ?z ?x)))) (not (exists (?z - block)
 (and (not (= ?z ?x)) (r3 ?x ?z)))))
  :effect (and(forall (?z - block) (when (and (not (= ?z ?x)) (not (r0 ?z ?x)) (r3 ?z ?x)) (not (r0 ?x ?z))))(forall (?z - block) (when (and (not (= ?z ?x)) (not (r0 ?z ?x)) (r3 ?z ?x)) (r1 ?x ?z)))(forall (?z - block) (when (and (not (= ?z ?x)) (not (r0 ?z ?x)) (r3 ?z ?x)) (r3 ?x ?z)))(forall (?z - block) (when (and (not (= ?z ?x)) (not (r1 ?z ?x)) (not (r3 ?z ?x))) (not (r0 ?x ?z))))(forall (?z - block) (when (and (not (= ?z ?x)) (not (r1 ?z ?x)) (not (r3 ?z ?x))) (r1 ?x ?z)))(forall (?z - block) (when (and (not (= ?z ?x)) (not (r1 ?z ?x)) (not (r3 ?z ?x))) (r3 ?x ?z)))(forall (?z - block ?w - block) (when (and (not (= ?z ?x)) (not (= ?w ?x)) (not (= ?w ?z)) (r0 ?x ?w) (r0 ?z ?w) (r1 ?z ?w) (not (r1 ?z ?x)) (not (r3 ?z ?w))) (not (r0 ?z ?w))))(forall (?z - block ?w - block) (when (and (not (= ?z ?x)) (not (= ?w ?x)) (not (= ?w ?z)) (r0 ?x ?w) (r0 ?z ?w) (r1 ?z ?w) (not (r1 ?z ?x)) (not (r3 ?z ?w))) (r3 ?z ?w)))))
 ; put-down-gm1-leaf1-ctx2: execute with g=-1 r=2; stands for offsets (g=-1,r=2) (g=1,r=2)
 ;   support=584 p=0.9840 lifted effects=3
 ;   other outcomes: 0.008:{-}, 0.007:{(r1 ?x ?x)}, 0.001:{(not (r1 ?x ?x))}
 (:action put-down-gm1-leaf1-ctx2
  :parameters ( ?x - block)
  :precondition (and (b0 ?x) (exists (?z - block)
 (and (not (= ?z ?x)) (r0 ?x ?z))) (not (exists (?z - block)
 (and (not (= ?z ?x)) (r0 ?z ?x)))) (exists (?z - block)
 (and (not (= ?z ?x)) (r3 ?x ?z))))
  :effect (and(forall (?z - block) (when (and (not (= ?z ?x)) (not (r0 ?z ?x)) (r3 ?z ?x)) (not (r0 ?x ?z))))(forall (?z - block) (when (and (not (= ?z ?x)) (not (r0 ?z ?x)) (r3 ?z ?x)) (r1 ?x ?z)))(forall (?z - block) (when (and (not (= ?z ?x)) (not (r0 ?z ?x)) (r3 ?z ?x)) (r3 ?x ?z)))(forall (?z - block) (when (and (not (= ?z ?x)) (not (r1 ?z ?x)) (not (r3 ?z ?x))) (not (r0 ?x ?z))))(forall (?z - block) (when (and (not (= ?z ?x)) (not (r1 ?z ?x)) (not (r3 ?z ?x))) (r1 ?x ?z)))(forall (?z - block) (when (and (not (= ?z ?x)) (not (r1 ?z ?x)) (not (r3 ?z ?x))) (r3 ?x ?z)))(forall (?z - block ?w - block) (when (and (not (= ?z ?x)) (not (= ?w ?x)) (not (= ?w ?z)) (r0 ?x ?w) (r0 ?z ?w) (r1 ?z ?w) (not (r1 ?z ?x)) (not (r3 ?z ?w))) (not (r0 ?z ?w))))(forall (?z - block ?w - block) (when (and (not (= ?z ?x)) (not (= ?w ?x)) (not (= ?w ?z)) (r0 ?x ?w) (r0 ?z ?w) (r1 ?z ?w) (not (r1 ?z ?x)) (not (r3 ?z ?w))) (r3 ?z ?w)))))
 ; put-down-gm1-leaf1-ctx3: execute with g=-1 r=2; stands for offsets (g=-1,r=2) (g=1,r=2)
 ;   support=272 p=0.9840 lifted effects=3
 ;   other outcomes: 0.008:{-}, 0.007:{(r1 ?x ?x)}, 0.001:{(not (r1 ?x ?x))}
 (:action put-down-gm1-leaf1-ctx3
  :parameters ( ?x - block)
  :precondition (and (b0 ?x) (exists (?z - block)
 (and (not (= ?z ?x)) (r0 ?x ?z))) (exists (?z - block)
 (and (not (= ?z ?x)) (r0 ?z ?x))))
  :effect (and(forall (?z - block) (when (and (not (= ?z ?x)) (not (r0 ?z ?x)) (r3 ?z ?x)) (not (r0 ?x ?z))))(forall (?z - block) (when (and (not (= ?z ?x)) (not (r0 ?z ?x)) (r3 ?z ?x)) (r1 ?x ?z)))(forall (?z - block) (when (and (not (= ?z ?x)) (not (r0 ?z ?x)) (r3 ?z ?x)) (r3 ?x ?z)))(forall (?z - block) (when (and (not (= ?z ?x)) (not (r1 ?z ?x)) (not (r3 ?z ?x))) (not (r0 ?x ?z))))(forall (?z - block) (when (and (not (= ?z ?x)) (not (r1 ?z ?x)) (not (r3 ?z ?x))) (r1 ?x ?z)))(forall (?z - block) (when (and (not (= ?z ?x)) (not (r1 ?z ?x)) (not (r3 ?z ?x))) (r3 ?x ?z)))(forall (?z - block ?w - block) (when (and (not (= ?z ?x)) (not (= ?w ?x)) (not (= ?w ?z)) (r0 ?x ?w) (r0 ?z ?w) (r1 ?z ?w) (not (r1 ?z ?x)) (not (r3 ?z ?w))) (not (r0 ?z ?w))))(forall (?z - block ?w - block) (when (and (not (= ?z ?x)) (not (= ?w ?x)) (not (= ?w ?z)) (r0 ?x ?w) (r0 ?z ?w) (r1 ?z ?w) (not (r1 ?z ?x)) (not (r3 ?z ?w))) (r3 ?z ?w)))))
 ; put-down-g0-leaf1-ctx1: execute with g=0 r=2; stands for offsets (g=0,r=2)
 ;   support=326 p=0.9877 lifted effects=3
 ;   other outcomes: 0.008:{(r1 ?x ?x)}, 0.003:{-}, 0.001:{(not (r1 ?x ?x))}
 (:action put-down-g0-leaf1-ctx1
  :parameters ( ?x - block)
  :precondition (and (b0 ?x) (exists (?z - block)
 (and (not (= ?z ?x)) (r0 ?x ?z))) (not (exists (?z - block)
 (and (not (= ?z ?x)) (r0 ?z ?x)))) (not (exists (?z - block)
 (and (not (= ?z ?x)) (r3 ?x ?z)))))
  :effect (and(forall (?z - block) (when (and (not (= ?z ?x)) (not (r0 ?z ?x)) (r0 ?z ?z) (r3 ?z ?x)) (not (r0 ?x ?z))))(forall (?z - block) (when (and (not (= ?z ?x)) (not (r0 ?z ?x)) (r0 ?z ?z) (r3 ?z ?x)) (r1 ?x ?z)))(forall (?z - block) (when (and (not (= ?z ?x)) (not (r0 ?z ?x)) (r0 ?z ?z) (r3 ?z ?x)) (r3 ?x ?z)))(forall (?z - block) (when (and (not (= ?z ?x)) (not (r1 ?z ?x)) (not (r3 ?z ?x))) (not (r0 ?x ?z))))(forall (?z - block) (when (and (not (= ?z ?x)) (not (r1 ?z ?x)) (not (r3 ?z ?x))) (r1 ?x ?z)))(forall (?z - block) (when (and (not (= ?z ?x)) (not (r1 ?z ?x)) (not (r3 ?z ?x))) (r3 ?x ?z)))(forall (?z - block ?w - block) (when (and (not (= ?z ?x)) (not (= ?w ?x)) (not (= ?w ?z)) (not (r0 ?w ?x)) (r0 ?z ?w) (r1 ?z ?w) (not (r3 ?z ?w)) (not (r3 ?z ?x))) (not (r0 ?z ?w))))(forall (?z - block ?w - block) (when (and (not (= ?z ?x)) (not (= ?w ?x)) (not (= ?w ?z)) (not (r0 ?w ?x)) (r0 ?z ?w) (r1 ?z ?w) (not (r3 ?z ?w)) (not (r3 ?z ?x))) (r3 ?z ?w)))))
 ; put-down-g0-leaf1-ctx2: execute with g=0 r=2; stands for offsets (g=0,r=2)
 ;   support=265 p=0.9877 lifted effects=3
 ;   other outcomes: 0.008:{(r1 ?x ?x)}, 0.003:{-}, 0.001:{(not (r1 ?x ?x))}
 (:action put-down-g0-leaf1-ctx2
  :parameters ( ?x - block)
  :precondition (and (b0 ?x) (exists (?z - block)
 (and (not (= ?z ?x)) (r0 ?x ?z))) (not (exists (?z - block)
 (and (not (= ?z ?x)) (r0 ?z ?x)))) (exists (?z - block)
 (and (not (= ?z ?x)) (r3 ?x ?z))))
  :effect (and(forall (?z - block) (when (and (not (= ?z ?x)) (not (r0 ?z ?x)) (r0 ?z ?z) (r3 ?z ?x)) (not (r0 ?x ?z))))(forall (?z - block) (when (and (not (= ?z ?x)) (not (r0 ?z ?x)) (r0 ?z ?z) (r3 ?z ?x)) (r1 ?x ?z)))(forall (?z - block) (when (and (not (= ?z ?x)) (not (r0 ?z ?x)) (r0 ?z ?z) (r3 ?z ?x)) (r3 ?x ?z)))(forall (?z - block) (when (and (not (= ?z ?x)) (not (r1 ?z ?x)) (not (r3 ?z ?x))) (not (r0 ?x ?z))))(forall (?z - block) (when (and (not (= ?z ?x)) (not (r1 ?z ?x)) (not (r3 ?z ?x))) (r1 ?x ?z)))(forall (?z - block) (when (and (not (= ?z ?x)) (not (r1 ?z ?x)) (not (r3 ?z ?x))) (r3 ?x ?z)))(forall (?z - block ?w - block) (when (and (not (= ?z ?x)) (not (= ?w ?x)) (not (= ?w ?z)) (not (r0 ?w ?x)) (r0 ?z ?w) (r1 ?z ?w) (not (r3 ?z ?w)) (not (r3 ?z ?x))) (not (r0 ?z ?w))))(forall (?z - block ?w - block) (when (and (not (= ?z ?x)) (not (= ?w ?x)) (not (= ?w ?z)) (not (r0 ?w ?x)) (r0 ?z ?w) (r1 ?z ?w) (not (r3 ?z ?w)) (not (r3 ?z ?x))) (r3 ?z ?w)))))
 ; put-down-g0-leaf1-ctx3: execute with g=0 r=2; stands for offsets (g=0,r=2)
 ;   support=138 p=0.9877 lifted effects=3
 ;   other outcomes: 0.008:{(r1 ?x ?x)}, 0.003:{-}, 0.001:{(not (r1 ?x ?x))}
 (:action put-down-g0-leaf1-ctx3
  :parameters ( ?x - block)
  :precondition (and (b0 ?x) (exists (?z - block)
 (and (not (= ?z ?x)) (r0 ?x ?z))) (exists (?z - block)
 (and (not (= ?z ?x)) (r0 ?z ?x))))
  :effect (and(forall (?z - block) (when (and (not (= ?z ?x)) (not (r0 ?z ?x)) (r0 ?z ?z) (r3 ?z ?x)) (not (r0 ?x ?z))))(forall (?z - block) (when (and (not (= ?z ?x)) (not (r0 ?z ?x)) (r0 ?z ?z) (r3 ?z ?x)) (r1 ?x ?z)))(forall (?z - block) (when (and (not (= ?z ?x)) (not (r0 ?z ?x)) (r0 ?z ?z) (r3 ?z ?x)) (r3 ?x ?z)))(forall (?z - block) (when (and (not (= ?z ?x)) (not (r1 ?z ?x)) (not (r3 ?z ?x))) (not (r0 ?x ?z))))(forall (?z - block) (when (and (not (= ?z ?x)) (not (r1 ?z ?x)) (not (r3 ?z ?x))) (r1 ?x ?z)))(forall (?z - block) (when (and (not (= ?z ?x)) (not (r1 ?z ?x)) (not (r3 ?z ?x))) (r3 ?x ?z)))(forall (?z - block ?w - block) (when (and (not (= ?z ?x)) (not (= ?w ?x)) (not (= ?w ?z)) (not (r0 ?w ?x)) (r0 ?z ?w) (r1 ?z ?w) (not (r3 ?z ?w)) (not (r3 ?z ?x))) (not (r0 ?z ?w))))(forall (?z - block ?w - block) (when (and (not (= ?z ?x)) (not (= ?w ?x)) (not (= ?w ?z)) (not (r0 ?w ?x)) (r0 ?z ?w) (r1 ?z ?w) (not (r3 ?z ?w)) (not (r3 ?z ?x))) (r3 ?z ?w)))))
 ; put-down-g0-leaf2-ctx1: execute with g=0 r=2; stands for offsets (g=0,r=2)
 ;   support=511 p=0.9757 lifted effects=3
 ;   other outcomes: 0.018:{-}, 0.006:{-}
 (:action put-down-g0-leaf2-ctx1
  :parameters ( ?x - block)
  :precondition (and (not (b0 ?x)) (exists (?z - block)
 (and (not (= ?z ?x)) (r0 ?x ?z))) (not (exists (?z - block)
 (and (not (= ?z ?x)) (r0 ?z ?x)))))
  :effect (and (r1 ?x ?x)(forall (?z - block) (when (and (not (= ?z ?x)) (not (r0 ?z ?x)) (r0 ?z ?z) (r3 ?z ?x)) (not (r0 ?x ?z))))(forall (?z - block) (when (and (not (= ?z ?x)) (not (r0 ?z ?x)) (r0 ?z ?z) (r3 ?z ?x)) (r1 ?x ?z)))(forall (?z - block) (when (and (not (= ?z ?x)) (not (r0 ?z ?x)) (r0 ?z ?z) (r3 ?z ?x)) (r3 ?x ?z)))(forall (?z - block) (when (and (not (= ?z ?x)) (not (r1 ?z ?x)) (not (r3 ?z ?x))) (not (r0 ?x ?z))))(forall (?z - block) (when (and (not (= ?z ?x)) (not (r1 ?z ?x)) (not (r3 ?z ?x))) (r1 ?x ?z)))(forall (?z - block) (when (and (not (= ?z ?x)) (not (r1 ?z ?x)) (not (r3 ?z ?x))) (r3 ?x ?z)))(forall (?z - block ?w - block) (when (and (not (= ?z ?x)) (not (= ?w ?x)) (not (= ?w ?z)) (not (r0 ?w ?x)) (r0 ?z ?w) (r1 ?z ?w) (not (r3 ?z ?w)) (not (r3 ?z ?x))) (not (r0 ?z ?w))))(forall (?z - block ?w - block) (when (and (not (= ?z ?x)) (not (= ?w ?x)) (not (= ?w ?z)) (not (r0 ?w ?x)) (r0 ?z ?w) (r1 ?z ?w) (not (r3 ?z ?w)) (not (r3 ?z ?x))) (r3 ?z ?w)))))
 ; put-down-g0-leaf2-ctx2: execute with g=0 r=2; stands for offsets (g=0,r=2)
 ;   support=106 p=0.9757 lifted effects=3
 ;   other outcomes: 0.018:{-}, 0.006:{-}
 (:action put-down-g0-leaf2-ctx2
  :parameters ( ?x - block)
  :precondition (and (not (b0 ?x)) (exists (?z - block)
 (and (not (= ?z ?x)) (r0 ?x ?z))) (exists (?z - block)
 (and (not (= ?z ?x)) (r0 ?z ?x))))
  :effect (and (r1 ?x ?x)(forall (?z - block) (when (and (not (= ?z ?x)) (not (r0 ?z ?x)) (r0 ?z ?z) (r3 ?z ?x)) (not (r0 ?x ?z))))(forall (?z - block) (when (and (not (= ?z ?x)) (not (r0 ?z ?x)) (r0 ?z ?z) (r3 ?z ?x)) (r1 ?x ?z)))(forall (?z - block) (when (and (not (= ?z ?x)) (not (r0 ?z ?x)) (r0 ?z ?z) (r3 ?z ?x)) (r3 ?x ?z)))(forall (?z - block) (when (and (not (= ?z ?x)) (not (r1 ?z ?x)) (not (r3 ?z ?x))) (not (r0 ?x ?z))))(forall (?z - block) (when (and (not (= ?z ?x)) (not (r1 ?z ?x)) (not (r3 ?z ?x))) (r1 ?x ?z)))(forall (?z - block) (when (and (not (= ?z ?x)) (not (r1 ?z ?x)) (not (r3 ?z ?x))) (r3 ?x ?z)))(forall (?z - block ?w - block) (when (and (not (= ?z ?x)) (not (= ?w ?x)) (not (= ?w ?z)) (not (r0 ?w ?x)) (r0 ?z ?w) (r1 ?z ?w) (not (r3 ?z ?w)) (not (r3 ?z ?x))) (not (r0 ?z ?w))))(forall (?z - block ?w - block) (when (and (not (= ?z ?x)) (not (= ?w ?x)) (not (= ?w ?z)) (not (r0 ?w ?x)) (r0 ?z ?w) (r1 ?z ?w) (not (r3 ?z ?w)) (not (r3 ?z ?x))) (r3 ?z ?w)))))
 ; pick-place-gm1-r1-leaf1-ctx1: execute with g=-1 r=1; stands for offsets (g=-1,r=1)
 ;   support=391 p=0.6281 lifted effects=0
 ;   other outcomes: 0.129:{-}, 0.098:{-}, 0.036:{(r0 ?x ?y) (not (r1 ?x ?y)) (not (r3 ?x ?y))} ...
 (:action pick-place-gm1-r1-leaf1-ctx1
  :parameters ( ?x - block ?y - block)
  :precondition (and (not (= ?x ?y)) (b0 ?x) (b0 ?y) (not (r0 ?x ?y)) (not (r0 ?y ?x)) (not (exists (?z - block)
 (and (not (= ?z ?x)) (r0 ?x ?z)))) (not (exists (?z - block)
 (and (not (= ?z ?y)) (r0 ?y ?z)))) (not (exists (?z - block)
 (and (not (= ?z ?x)) (r0 ?z ?x)))))
  :effect (and (not (r3 ?x ?y))))
 ; pick-place-gm1-r1-leaf1-ctx2: execute with g=-1 r=1; stands for offsets (g=-1,r=1)
 ;   support=52 p=0.6281 lifted effects=0
 ;   other outcomes: 0.129:{-}, 0.098:{-}, 0.036:{(r0 ?x ?y) (not (r1 ?x ?y)) (not (r3 ?x ?y))} ...
 (:action pick-place-gm1-r1-leaf1-ctx2
  :parameters ( ?x - block ?y - block)
  :precondition (and (not (= ?x ?y)) (b0 ?x) (b0 ?y) (not (r0 ?x ?y)) (not (r0 ?y ?x)) (not (exists (?z - block)
 (and (not (= ?z ?x)) (r0 ?x ?z)))) (not (exists (?z - block)
 (and (not (= ?z ?y)) (r0 ?y ?z)))) (exists (?z - block)
 (and (not (= ?z ?x)) (r0 ?z ?x))))
  :effect (and (not (r3 ?x ?y))))
 ; pick-place-gm1-r1-leaf1-ctx3: execute with g=-1 r=1; stands for offsets (g=-1,r=1)
 ;   support=75 p=0.6281 lifted effects=0
 ;   other outcomes: 0.129:{-}, 0.098:{-}, 0.036:{(r0 ?x ?y) (not (r1 ?x ?y)) (not (r3 ?x ?y))} ...
 (:action pick-place-gm1-r1-leaf1-ctx3
  :parameters ( ?x - block ?y - block)
  :precondition (and (not (= ?x ?y)) (b0 ?x) (b0 ?y) (not (r0 ?x ?y)) (not (r0 ?y ?x)) (not (exists (?z - block)
 (and (not (= ?z ?x)) (r0 ?x ?z)))) (exists (?z - block)
 (and (not (= ?z ?y)) (r0 ?y ?z))))
  :effect (and (not (r3 ?x ?y))))
 ; pick-place-gm1-r1-leaf1-ctx4: execute with g=-1 r=1; stands for offsets (g=-1,r=1)
 ;   support=87 p=0.6281 lifted effects=0
 ;   other outcomes: 0.129:{-}, 0.098:{-}, 0.036:{(r0 ?x ?y) (not (r1 ?x ?y)) (not (r3 ?x ?y))} ...
 (:action pick-place-gm1-r1-leaf1-ctx4
  :parameters ( ?x - block ?y - block)
  :precondition (and (not (= ?x ?y)) (b0 ?x) (b0 ?y) (not (r0 ?x ?y)) (not (r0 ?y ?x)) (exists (?z - block)
 (and (not (= ?z ?x)) (r0 ?x ?z))))
  :effect (and (not (r3 ?x ?y))))
 ; pick-place-gm1-r1-leaf2-ctx1: execute with g=-1 r=1; stands for offsets (g=-1,r=1)
 ;   support=112 p=0.6794 lifted effects=0
 ;   other outcomes: 0.130:{(not (r0 ?x ?y))}, 0.053:{-}, 0.050:{(not (r0 ?x ?y)) (r1 ?x ?y) (r3 ?x ?y)} ...
 (:action pick-place-gm1-r1-leaf2-ctx1
  :parameters ( ?x - block ?y - block)
  :precondition (and (not (= ?x ?y)) (b0 ?x) (b0 ?y) (r0 ?x ?y) (not (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r2 ?z ?x)))))
  :effect (and (not (r0 ?x ?y)) (r1 ?x ?y)))
 ; pick-place-gm1-r1-leaf2-ctx2: execute with g=-1 r=1; stands for offsets (g=-1,r=1)
 ;   support=78 p=0.6794 lifted effects=0
 ;   other outcomes: 0.130:{(not (r0 ?x ?y))}, 0.053:{-}, 0.050:{(not (r0 ?x ?y)) (r1 ?x ?y) (r3 ?x ?y)} ...
 (:action pick-place-gm1-r1-leaf2-ctx2
  :parameters ( ?x - block ?y - block)
  :precondition (and (not (= ?x ?y)) (b0 ?x) (b0 ?y) (r0 ?x ?y) (not (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r0 ?z ?y)))) (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r2 ?z ?x))))
  :effect (and (not (r0 ?x ?y)) (r1 ?x ?y)))
 ; pick-place-gm1-r1-leaf2-ctx3: execute with g=-1 r=1; stands for offsets (g=-1,r=1)
 ;   support=72 p=0.6794 lifted effects=0
 ;   other outcomes: 0.130:{(not (r0 ?x ?y))}, 0.053:{-}, 0.050:{(not (r0 ?x ?y)) (r1 ?x ?y) (r3 ?x ?y)} ...
 (:action pick-place-gm1-r1-leaf2-ctx3
  :parameters ( ?x - block ?y - block)
  :precondition (and (not (= ?x ?y)) (b0 ?x) (b0 ?y) (r0 ?x ?y) (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r0 ?z ?y))) (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r2 ?z ?x))))
  :effect (and (not (r0 ?x ?y)) (r1 ?x ?y)))
 ; pick-place-gm1-r1-leaf3-ctx1: execute with g=-1 r=1; stands for offsets (g=-1,r=1)
 ;   support=80 p=0.5814 lifted effects=0
 ;   other outcomes: 0.367:{(not (r0 ?x ?y)) (r1 ?x ?y) (r3 ?x ?y)}, 0.028:{(not (r0 ?x ?y))}, 0.009:{-} ...
 (:action pick-place-gm1-r1-leaf3-ctx1
  :parameters ( ?x - block ?y - block)
  :precondition (and (not (= ?x ?y)) (b0 ?x) (not (b0 ?y)) (r0 ?x ?y) (not (r1 ?x ?y)))
  :effect (and (not (r0 ?x ?y)) (r3 ?x ?y)))
 ; pick-place-gm1-r1-leaf3-ctx2: execute with g=-1 r=1; stands for offsets (g=-1,r=1)
 ;   support=68 p=0.5814 lifted effects=0
 ;   other outcomes: 0.367:{(not (r0 ?x ?y)) (r1 ?x ?y) (r3 ?x ?y)}, 0.028:{(not (r0 ?x ?y))}, 0.009:{-} ...
 (:action pick-place-gm1-r1-leaf3-ctx2
  :parameters ( ?x - block ?y - block)
  :precondition (and (not (= ?x ?y)) (b0 ?x) (not (b0 ?y)) (r0 ?x ?y) (r1 ?x ?y) (not (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r2 ?z ?x)))))
  :effect (and (not (r0 ?x ?y)) (r3 ?x ?y)))
 ; pick-place-gm1-r1-leaf3-ctx3: execute with g=-1 r=1; stands for offsets (g=-1,r=1)
 ;   support=67 p=0.5814 lifted effects=0
 ;   other outcomes: 0.367:{(not (r0 ?x ?y)) (r1 ?x ?y) (r3 ?x ?y)}, 0.028:{(not (r0 ?x ?y))}, 0.009:{-} ...
 (:action pick-place-gm1-r1-leaf3-ctx3
  :parameters ( ?x - block ?y - block)
  :precondition (and (not (= ?x ?y)) (b0 ?x) (not (b0 ?y)) (r0 ?x ?y) (r1 ?x ?y) (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r2 ?z ?x))))
  :effect (and (not (r0 ?x ?y)) (r3 ?x ?y)))
 ; pick-place-g1-rm1-leaf1-ctx1: execute with g=1 r=-1; stands for offsets (g=1,r=-1)
 ;   support=82 p=0.7217 lifted effects=0
 ;   other outcomes: 0.076:{-}, 0.072:{-}, 0.052:{(r0 ?x ?y) (not (r1 ?x ?y)) (not (r3 ?x ?y))} ...
 (:action pick-place-g1-rm1-leaf1-ctx1
  :parameters ( ?x - block ?y - block)
  :precondition (and (not (= ?x ?y)) (b0 ?x) (b0 ?y) (r3 ?x ?y) (r3 ?y ?x) (not (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r2 ?z ?x)))))
  :effect (and (r0 ?x ?y) (not (r3 ?x ?y))))
 ; pick-place-g1-rm1-leaf1-ctx2: execute with g=1 r=-1; stands for offsets (g=1,r=-1)
 ;   support=257 p=0.7217 lifted effects=0
 ;   other outcomes: 0.076:{-}, 0.072:{-}, 0.052:{(r0 ?x ?y) (not (r1 ?x ?y)) (not (r3 ?x ?y))} ...
 (:action pick-place-g1-rm1-leaf1-ctx2
  :parameters ( ?x - block ?y - block)
  :precondition (and (not (= ?x ?y)) (b0 ?x) (b0 ?y) (r3 ?x ?y) (r3 ?y ?x) (not (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r0 ?x ?z)))) (not (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r0 ?z ?x)))) (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r2 ?z ?x))))
  :effect (and (r0 ?x ?y) (not (r3 ?x ?y))))
 ; pick-place-g1-rm1-leaf1-ctx3: execute with g=1 r=-1; stands for offsets (g=1,r=-1)
 ;   support=56 p=0.7217 lifted effects=0
 ;   other outcomes: 0.076:{-}, 0.072:{-}, 0.052:{(r0 ?x ?y) (not (r1 ?x ?y)) (not (r3 ?x ?y))} ...
 (:action pick-place-g1-rm1-leaf1-ctx3
  :parameters ( ?x - block ?y - block)
  :precondition (and (not (= ?x ?y)) (b0 ?x) (b0 ?y) (r3 ?x ?y) (r3 ?y ?x) (not (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r0 ?x ?z)))) (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r0 ?z ?x))) (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r2 ?z ?x))))
  :effect (and (r0 ?x ?y) (not (r3 ?x ?y))))
 ; pick-place-g1-rm1-leaf1-ctx4: execute with g=1 r=-1; stands for offsets (g=1,r=-1)
 ;   support=65 p=0.7217 lifted effects=0
 ;   other outcomes: 0.076:{-}, 0.072:{-}, 0.052:{(r0 ?x ?y) (not (r1 ?x ?y)) (not (r3 ?x ?y))} ...
 (:action pick-place-g1-rm1-leaf1-ctx4
  :parameters ( ?x - block ?y - block)
  :precondition (and (not (= ?x ?y)) (b0 ?x) (b0 ?y) (r3 ?x ?y) (r3 ?y ?x) (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r0 ?x ?z))) (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r2 ?z ?x))))
  :effect (and (r0 ?x ?y) (not (r3 ?x ?y))))
 ; pick-place-g1-rm1-leaf2-ctx1: execute with g=1 r=-1; stands for offsets (g=1,r=-1)
 ;   support=82 p=0.6424 lifted effects=0
 ;   other outcomes: 0.295:{(not (r0 ?x ?y)) (r1 ?x ?y) (r3 ?x ?y)}, 0.023:{-}, 0.020:{(r1 ?x ?y) (r3 ?x ?y)} ...
 (:action pick-place-g1-rm1-leaf2-ctx1
  :parameters ( ?x - block ?y - block)
  :precondition (and (not (= ?x ?y)) (b0 ?x) (not (b0 ?y)) (not (r1 ?x ?y)) (not (r3 ?x ?y)))
  :effect (and (r1 ?x ?y)))
 ; pick-place-g1-rm1-leaf2-ctx2: execute with g=1 r=-1; stands for offsets (g=1,r=-1)
 ;   support=126 p=0.6424 lifted effects=0
 ;   other outcomes: 0.295:{(not (r0 ?x ?y)) (r1 ?x ?y) (r3 ?x ?y)}, 0.023:{-}, 0.020:{(r1 ?x ?y) (r3 ?x ?y)} ...
 (:action pick-place-g1-rm1-leaf2-ctx2
  :parameters ( ?x - block ?y - block)
  :precondition (and (not (= ?x ?y)) (b0 ?x) (b0 ?y) (not (r1 ?x ?y)) (not (r3 ?x ?y)) (not (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r2 ?z ?x)))))
  :effect (and (r1 ?x ?y)))
 ; pick-place-g1-rm1-leaf2-ctx3: execute with g=1 r=-1; stands for offsets (g=1,r=-1)
 ;   support=94 p=0.6424 lifted effects=0
 ;   other outcomes: 0.295:{(not (r0 ?x ?y)) (r1 ?x ?y) (r3 ?x ?y)}, 0.023:{-}, 0.020:{(r1 ?x ?y) (r3 ?x ?y)} ...
 (:action pick-place-g1-rm1-leaf2-ctx3
  :parameters ( ?x - block ?y - block)
  :precondition (and (not (= ?x ?y)) (b0 ?x) (b0 ?y) (not (r1 ?x ?y)) (not (r3 ?x ?y)) (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r2 ?z ?x))))
  :effect (and (r1 ?x ?y)))
 ; pick-place-g1-rm1-leaf3-ctx1: execute with g=1 r=-1; stands for offsets (g=1,r=-1)
 ;   support=80 p=0.6079 lifted effects=0
 ;   other outcomes: 0.132:{-}, 0.119:{-}, 0.066:{(r0 ?x ?y)} ...
 (:action pick-place-g1-rm1-leaf3-ctx1
  :parameters ( ?x - block ?y - block)
  :precondition (and (not (= ?x ?y)) (b0 ?x) (r1 ?x ?y) (not (r1 ?y ?y)) (not (r3 ?x ?y)))
  :effect (and (not (r0 ?x ?y)) (r3 ?x ?y)))
 ; pick-place-g1-rm1-leaf3-ctx2: execute with g=1 r=-1; stands for offsets (g=1,r=-1)
 ;   support=81 p=0.6079 lifted effects=0
 ;   other outcomes: 0.132:{-}, 0.119:{-}, 0.066:{(r0 ?x ?y)} ...
 (:action pick-place-g1-rm1-leaf3-ctx2
  :parameters ( ?x - block ?y - block)
  :precondition (and (not (= ?x ?y)) (b0 ?x) (r1 ?x ?y) (r1 ?y ?y) (not (r3 ?x ?y)) (not (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r2 ?z ?x)))))
  :effect (and (not (r0 ?x ?y)) (r3 ?x ?y)))
 ; pick-place-g1-rm1-leaf3-ctx3: execute with g=1 r=-1; stands for offsets (g=1,r=-1)
 ;   support=66 p=0.6079 lifted effects=0
 ;   other outcomes: 0.132:{-}, 0.119:{-}, 0.066:{(r0 ?x ?y)} ...
 (:action pick-place-g1-rm1-leaf3-ctx3
  :parameters ( ?x - block ?y - block)
  :precondition (and (not (= ?x ?y)) (b0 ?x) (r1 ?x ?y) (r1 ?y ?y) (not (r3 ?x ?y)) (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r2 ?z ?x))))
  :effect (and (not (r0 ?x ?y)) (r3 ?x ?y)))
 ; pick-place-gm1-r0-leaf1-ctx1: execute with g=-1 r=0; stands for offsets (g=-1,r=0)
 ;   support=121 p=0.7096 lifted effects=0
 ;   other outcomes: 0.139:{-}, 0.064:{-}, 0.038:{(r0 ?x ?y) (not (r1 ?x ?y)) (not (r3 ?x ?y))} ...
 (:action pick-place-gm1-r0-leaf1-ctx1
  :parameters ( ?x - block ?y - block)
  :precondition (and (not (= ?x ?y)) (b0 ?x) (r1 ?y ?y) (r3 ?x ?y) (not (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r2 ?z ?x)))))
  :effect (and (r0 ?x ?y) (not (r3 ?x ?y))))
 ; pick-place-gm1-r0-leaf1-ctx2: execute with g=-1 r=0; stands for offsets (g=-1,r=0)
 ;   support=298 p=0.7096 lifted effects=0
 ;   other outcomes: 0.139:{-}, 0.064:{-}, 0.038:{(r0 ?x ?y) (not (r1 ?x ?y)) (not (r3 ?x ?y))} ...
 (:action pick-place-gm1-r0-leaf1-ctx2
  :parameters ( ?x - block ?y - block)
  :precondition (and (not (= ?x ?y)) (b0 ?x) (not (r1 ?x ?x)) (r1 ?y ?y) (r3 ?x ?y) (not (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r0 ?x ?z)))) (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r2 ?z ?x))))
  :effect (and (r0 ?x ?y) (not (r3 ?x ?y))))
 ; pick-place-gm1-r0-leaf1-ctx3: execute with g=-1 r=0; stands for offsets (g=-1,r=0)
 ;   support=75 p=0.7096 lifted effects=0
 ;   other outcomes: 0.139:{-}, 0.064:{-}, 0.038:{(r0 ?x ?y) (not (r1 ?x ?y)) (not (r3 ?x ?y))} ...
 (:action pick-place-gm1-r0-leaf1-ctx3
  :parameters ( ?x - block ?y - block)
  :precondition (and (not (= ?x ?y)) (b0 ?x) (r1 ?x ?x) (r1 ?y ?y) (r3 ?x ?y) (not (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r0 ?x ?z)))) (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r2 ?z ?x))))
  :effect (and (r0 ?x ?y) (not (r3 ?x ?y))))
 ; pick-place-gm1-r0-leaf1-ctx4: execute with g=-1 r=0; stands for offsets (g=-1,r=0)
 ;   support=112 p=0.7096 lifted effects=0
 ;   other outcomes: 0.139:{-}, 0.064:{-}, 0.038:{(r0 ?x ?y) (not (r1 ?x ?y)) (not (r3 ?x ?y))} ...
 (:action pick-place-gm1-r0-leaf1-ctx4
  :parameters ( ?x - block ?y - block)
  :precondition (and (not (= ?x ?y)) (b0 ?x) (r1 ?y ?y) (r3 ?x ?y) (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r0 ?x ?z))) (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r2 ?z ?x))))
  :effect (and (r0 ?x ?y) (not (r3 ?x ?y))))
 ; pick-place-gm1-r0-leaf2-ctx1: execute with g=-1 r=0; stands for offsets (g=-1,r=0)
 ;   support=135 p=0.6413 lifted effects=0
 ;   other outcomes: 0.102:{(r0 ?x ?y) (not (r3 ?x ?y))}, 0.060:{(not (r3 ?x ?y))}, 0.045:{-} ...
 (:action pick-place-gm1-r0-leaf2-ctx1
  :parameters ( ?x - block ?y - block)
  :precondition (and (not (= ?x ?y)) (b0 ?x) (not (r0 ?x ?y)) (not (r0 ?y ?x)) (not (r1 ?y ?y)) (not (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r2 ?z ?x)))))
  :effect (and (r0 ?x ?y) (not (r1 ?x ?y)) (not (r3 ?x ?y))))
 ; pick-place-gm1-r0-leaf2-ctx2: execute with g=-1 r=0; stands for offsets (g=-1,r=0)
 ;   support=268 p=0.6413 lifted effects=0
 ;   other outcomes: 0.102:{(r0 ?x ?y) (not (r3 ?x ?y))}, 0.060:{(not (r3 ?x ?y))}, 0.045:{-} ...
 (:action pick-place-gm1-r0-leaf2-ctx2
  :parameters ( ?x - block ?y - block)
  :precondition (and (not (= ?x ?y)) (b0 ?x) (not (r0 ?x ?y)) (not (r0 ?y ?x)) (not (r1 ?y ?y)) (not (exists (?z - block)
 (and (not (= ?z ?x)) (r0 ?x ?z)))) (not (exists (?z - block)
 (and (not (= ?z ?y)) (r0 ?y ?z)))) (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r2 ?z ?x))))
  :effect (and (r0 ?x ?y) (not (r1 ?x ?y)) (not (r3 ?x ?y))))
 ; pick-place-gm1-r0-leaf2-ctx3: execute with g=-1 r=0; stands for offsets (g=-1,r=0)
 ;   support=69 p=0.6413 lifted effects=0
 ;   other outcomes: 0.102:{(r0 ?x ?y) (not (r3 ?x ?y))}, 0.060:{(not (r3 ?x ?y))}, 0.045:{-} ...
 (:action pick-place-gm1-r0-leaf2-ctx3
  :parameters ( ?x - block ?y - block)
  :precondition (and (not (= ?x ?y)) (b0 ?x) (not (r0 ?x ?y)) (not (r0 ?y ?x)) (not (r1 ?y ?y)) (exists (?z - block)
 (and (not (= ?z ?x)) (r0 ?x ?z))) (not (exists (?z - block)
 (and (not (= ?z ?y)) (r0 ?y ?z)))) (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r2 ?z ?x))))
  :effect (and (r0 ?x ?y) (not (r1 ?x ?y)) (not (r3 ?x ?y))))
 ; pick-place-gm1-r0-leaf2-ctx4: execute with g=-1 r=0; stands for offsets (g=-1,r=0)
 ;   support=133 p=0.6413 lifted effects=0
 ;   other outcomes: 0.102:{(r0 ?x ?y) (not (r3 ?x ?y))}, 0.060:{(not (r3 ?x ?y))}, 0.045:{-} ...
 (:action pick-place-gm1-r0-leaf2-ctx4
  :parameters ( ?x - block ?y - block)
  :precondition (and (not (= ?x ?y)) (b0 ?x) (not (r0 ?x ?y)) (not (r0 ?y ?x)) (not (r1 ?y ?y)) (exists (?z - block)
 (and (not (= ?z ?y)) (r0 ?y ?z))) (exists (?z - block)
 (and (not (= ?z ?x)) (not (= ?z ?y)) (r2 ?z ?x))))
  :effect (and (r0 ?x ?y) (not (r1 ?x ?y)) (not (r3 ?x ?y))))
)
