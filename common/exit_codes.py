"""The exit codes of every entry point (`python -m perception.collect`, `learning.train`,
`symbolic.extract`, `planning.solve`, `benchmarks.*`, ...): one list for the whole project,
in the manner of Fast Downward's driver/returncodes.py.

    OK              0    done: the stage finished (planning.solve: the goal was reached, or,
                         without --execute, a plan was found)
    FAILED          1    a stage failed on input that was well formed: unreadable data or
                         checkpoint, a worker that died, an OS error while writing, a
                         benchmark stage that failed; one line on stderr names it
    BAD_INPUT       2    the user's input is wrong: an unknown or malformed flag, a number out
                         of range, a missing input file or folder, an output folder that holds
                         something else, benchmarks/results from a tree with uncommitted
                         changes (benchmarks.common.check_out; --allow-dirty); one line on
                         stderr names the flag or the path, and nothing was written
    NO_PLAN         3    the domain has no plan for the problem (planning.solve); an extraction
                         that yields no operator at all, i.e. a domain that can plan nothing
                         (symbolic.extract)
    PLANNER_FAILED  4    the planner failed, timed out or is not installed (planning.solve)
    NOT_REACHED     5    the plan was executed but the goal was not reached (planning.solve)
    INTERRUPTED   130    Ctrl-C (SIGINT) or SIGTERM (kill): one line on stderr; what
                         was finished is kept and a rerun (or --resume) continues it, half
                         written outputs are removed (128 + SIGINT, as a shell reports it)
"""

OK = 0
FAILED = 1
BAD_INPUT = 2
NO_PLAN = 3
PLANNER_FAILED = 4
NOT_REACHED = 5
INTERRUPTED = 130

NAMES = {OK: "OK", FAILED: "FAILED", BAD_INPUT: "BAD_INPUT", NO_PLAN: "NO_PLAN",
         PLANNER_FAILED: "PLANNER_FAILED", NOT_REACHED: "NOT_REACHED", INTERRUPTED: "INTERRUPTED"}
