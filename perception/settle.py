"""Settling and sleeping of the blocks in `perception.world`: how fast the blocks move, the
loops that step the world until they come to rest, and the fast mode's sleeping blocks
(`WorldConfig.sleep_at_rest`). The loops step through the world's own `step` (which counts
the simulated steps); every query passes the world's pybullet client."""

from __future__ import annotations

import math

import pybullet as pb


def max_speed(client: int, bodies) -> float:
    """Largest linear speed (m/s) or rim speed of rotation (rad/s * 5 cm) among bodies."""
    fastest = 0.0  # squared
    for body in bodies:
        (vx, vy, vz), (wx, wy, wz) = pb.getBaseVelocity(body, physicsClientId=client)
        fastest = max(fastest, vx * vx + vy * vy + vz * vz, 0.0025 * (wx * wx + wy * wy + wz * wz))
    return math.sqrt(fastest)


def until_rest(step, client: int, bodies, tol: float, max_steps: int, every: int = 4) -> bool:
    """Step (`every` steps at a time) until every body moves slower than `tol` at two checks in a
    row, or `max_steps` are done; -> whether they came to rest."""
    done, quiet = 0, 0
    while done < max_steps and quiet < 2:
        step(every)
        done += every
        quiet = quiet + 1 if max_speed(client, bodies) < tol else 0
    return quiet >= 2


def until_calm(step, client: int, bodies, max_steps: int, tol: float = 0.02, every: int = 4) -> None:
    """Step (`every` steps at a time) until every body moves slower than `tol` once, or
    `max_steps` are done: what the lift set in motion, the held block excepted."""
    done = 0
    while done < max_steps:
        step(every)
        done += every
        if max_speed(client, bodies) < tol:
            break


class Sleepers:
    """The fast mode's sleeping blocks of one world (`enabled`: `WorldConfig.sleep_at_rest` in
    the fast mode; otherwise every call does nothing or finds nothing asleep).

    A sleeping block costs the solver nothing and stays where it is until something awake
    touches it (which wakes it, and everything touching it, in the same step) or it is moved
    by hand (`wake_moved`)."""

    def __init__(self, client: int, enabled: bool):
        self.enabled = enabled
        self._cid = dict(physicsClientId=client)
        self._asleep = {}  # body -> its pose when put to sleep (`sleep`)

    def allow(self, body: int) -> None:
        """Let a new block sleep, but only explicitly (`sleep`): a body falls asleep by itself
        only after moving slower than 0.1 mm/s for two simulated seconds."""
        if self.enabled:
            pb.changeDynamics(body, -1, activationState=pb.ACTIVATION_STATE_ENABLE_SLEEPING,
                              sleepThreshold=1e-8, **self._cid)

    def forget(self) -> None:
        """A new scene: nothing is asleep."""
        self._asleep = {}

    def sleep(self, bodies) -> None:
        """Put resting blocks to sleep (their velocities, below the settle tolerance, set to zero)."""
        if self.enabled:
            for body in bodies:
                pb.resetBaseVelocity(body, (0, 0, 0), (0, 0, 0), **self._cid)
                pb.changeDynamics(body, -1, activationState=pb.ACTIVATION_STATE_SLEEP, **self._cid)
                self._asleep[body] = pb.getBasePositionAndOrientation(body, **self._cid)

    def wake(self, bodies) -> None:
        for body in bodies:
            if self._asleep.pop(body, None) is not None:
                pb.changeDynamics(body, -1, activationState=pb.ACTIVATION_STATE_WAKE_UP, **self._cid)

    def wake_moved(self) -> None:
        """Wake the sleeping blocks that were moved by hand since (e.g. by resetBasePositionAndOrientation
        from outside), which does not wake a body by itself."""
        moved = [b for b, pose in self._asleep.items() if pb.getBasePositionAndOrientation(b, **self._cid) != pose]
        self.wake(moved)
