"""The closed loop of controller.layout = "modules" (docs/bus.md): the head's and every module's
step as events in time, their messages over a model of the bus, the plant between the events.

What happens, in simulated time (the head's clock):
- module i ticks every T_s (1 + d_i), d_i drawn from [-bus.drift_ppm, bus.drift_ppm] ppm: it
  samples q_i, qd_i, tau_c_i and sends its STATE; if it has not stepped since its last tick (no
  new TARGET came), it first steps with the TARGET it holds;
- a message occupies the shared bus for its frames' time (mrmgen.buses, in the order sent) and
  arrives bus.latency_s plus a uniform draw from [0, bus.jitter_s] after; with probability
  bus.loss it is corrupted (one bit flipped) and every receiver's checksum drops it;
- the head steps when it holds a new STATE of every module, at the latest 1.5 T_s after its last
  step (then with the STATEs it holds), sampling the force sensor; its TARGETs go out at once;
- module i steps when a new TARGET for it arrives, once per tick, reading its sensors then;
- a node's messages age in its own steps; one older than bus.timeout_s stops the node for good
  (zero torque, BUS_TIMEOUT), a stopped head stops every module (UPSTREAM_FAULT).
Computation takes no time, as in the central loop; sensors read at an instant see the torque held
just before it. With the ideal bus every event of a period falls on t_k, in the order of the
central step, and the loop is the central loop's, number for number.
"""

from __future__ import annotations

import heapq
import itertools
import time
from dataclasses import dataclass

import numpy as np

from mrmgen.buses import bus_budget, timeout_periods, timeout_s
from mrmgen.runtime.progress import progress_bar
from mrmgen.runtime.simulation.plant_layout import sense_layout
from mrmgen.status import NODE_STATUS

BUS_STREAM = 2  # default_rng([seed, BUS_STREAM]): the drifts, jitter and losses of a seed
HEAD_DEADLINE = 1.5  # periods after its last step the head steps with the STATEs it holds
_TICK, _ARRIVAL, _TIMER = 0, 1, 2  # the order of events at one instant
_RX_USED = 0
_TIMEOUT = NODE_STATUS["BUS_TIMEOUT"]


@dataclass
class BusModel:
    """The shared medium: each message's transmission time, then latency, jitter and loss."""

    tx: dict[tuple[str, int], float]  # (message, node) -> seconds on the bus
    latency: float
    jitter: float
    loss: float
    rng: np.random.Generator
    free: float = 0.0  # when the bus is next idle
    sent: int = 0
    lost: int = 0

    def send(self, t: float, kind: str, node: int, msg: bytes) -> tuple[float, bytes, bool]:
        """(arrival time, the bytes that arrive, whether they were corrupted) of `msg` sent at t."""
        start = max(t, self.free)
        self.free = start + self.tx[(kind, node)]
        arrival = self.free + self.latency + (self.rng.uniform(0.0, self.jitter) if self.jitter else 0.0)
        self.sent += 1
        if self.loss and self.rng.random() < self.loss:
            data = bytearray(msg)
            bit = int(self.rng.integers(8 * len(data)))
            data[bit // 8] ^= 1 << (bit % 8)
            self.lost += 1
            return arrival, bytes(data), True
        return arrival, msg, False


def bus_loop(pl, nodes, N: int, noise, weight_every: int, shown, seed: int):
    """The loop of the module docstring for N periods of the compiled plant `pl` with the nodes
    (runtime.modules.Nodes): the Trajectory's logged arrays, the wall time, the bus's metrics."""
    chain = pl.chain
    n, ts = chain.n, pl.ts
    b = chain.bus
    budget = bus_budget(chain, nodes.precision)
    rng = np.random.default_rng([seed, BUS_STREAM])
    drift = rng.uniform(-1.0, 1.0, n) * b.drift_ppm * 1e-6
    bus = BusModel({(m.message, m.node): m.time_s for m in budget.messages}, b.latency_s, b.jitter_s, b.loss, rng)
    nodes.set_timeout(timeout_periods(chain))
    head, mods = nodes.head, nodes.modules
    lay = sense_layout(n)
    sl_tc, sl_f, sl_x, sl_xhd = lay["tau_c"], lay["f"], lay["x"], lay["x_hd"]

    Q, QD, QDES, TAU, TC, ZS = (np.zeros((N, n)) for _ in range(6))
    F, X, XHD, XHAT = (np.zeros((N, 3)) for _ in range(4))
    ST = np.zeros(N, dtype=int)
    W2 = np.zeros(((N + weight_every - 1) // weight_every, n, 25))
    heap: list = []
    order = itertools.count()

    def push(t: float, prio: int, what: str, *args) -> None:
        heapq.heappush(heap, (t, prio, next(order), what, args))

    for i in range(n):
        push(0.0, _TICK, "tick", i, 0)
    timer = [0]  # the head's deadline event that is current
    push(HEAD_DEADLINE * ts, _TIMER, "deadline", 0)
    tau_now = np.zeros(n)
    stepped = [True] * n  # stepped since its last tick
    stats = dict.fromkeys(("deadline_steps", "head_timer_steps", "max_target_age"), 0)
    first_timeout: list[float] = []
    state = {"t": 0.0, "out": pl.sense(0.0), "k": 0, "status": 0, "steps": 0}
    x0 = state["out"][sl_x].copy()

    def reading(i: int) -> tuple[float, float, float]:
        e, out, y = noise[state["k"]], state["out"], pl.y
        return y[i] + e[i], y[n + i] + e[n + i], out[sl_tc][i] + e[2 * n + i]

    def note(st: int, t: float) -> None:
        state["steps"] += 1
        if st and not state["status"]:
            state["status"] = st
        if st == _TIMEOUT and not first_timeout:
            first_timeout.append(t)

    def module_step(i: int, t: float) -> None:
        stats["max_target_age"] = max(stats["max_target_age"], mods[i].internals()["age"])  # as the step sees it
        tau, st = mods[i].step(*reading(i))
        tau_now[i] = tau
        stepped[i] = True
        note(st, t)

    def head_step(t: float) -> None:
        st, targets = head.step(state["out"][sl_f] + noise[state["k"]][3 * n :])
        note(st, t)
        for i, msg in enumerate(targets):
            arrival, data, _ = bus.send(t, "target", i + 1, msg)
            push(arrival, _ARRIVAL, "target", i, data)
        timer[0] += 1
        push(t + HEAD_DEADLINE * ts, _TIMER, "deadline", timer[0])

    def handle(t: float, what: str, args: tuple) -> None:
        if what == "tick":
            i, count = args
            if not stepped[i]:  # no new target since its last tick: step with the one it holds
                stats["deadline_steps"] += 1
                module_step(i, t)
            stepped[i] = False
            _, msg = mods[i].sense(*reading(i))
            arrival, data, _ = bus.send(t, "state", i + 1, msg)
            push(arrival, _ARRIVAL, "state", i, data)
            push((count + 1) * ts * (1.0 + drift[i]), _TICK, "tick", i, count + 1)
        elif what == "state":
            i, data = args
            head.receive(data)
            for mod in mods[i + 1 :]:
                mod.receive(data)
            if head.ready():
                head_step(t)
        elif what == "target":
            i, data = args
            for j in range(i, n):
                rx = mods[j].receive(data)
                if j == i and rx == _RX_USED and not stepped[i]:
                    module_step(i, t)
        else:  # the head's deadline: no step since the last one
            stats["head_timer_steps"] += 1
            head_step(t)

    bar = progress_bar(N, f"simulate {chain.name} (modules over {b.kind})", shown, unit="period")
    t_start = time.perf_counter()
    for k in range(N):
        t_k, t_next = k * ts, (k + 1) * ts
        state.update(k=k, status=0, steps=0, t=t_k, out=pl.sense(t_k))
        out = state["out"]
        Q[k], QD[k], TC[k], F[k], X[k], XHD[k] = pl.y[:n], pl.y[n:], out[sl_tc], out[sl_f], out[sl_x], out[sl_xhd]
        logged = False
        while heap and heap[0][0] < t_next:
            t_e, _, _, what, args = heapq.heappop(heap)
            if what == "deadline" and args[0] != timer[0]:
                continue  # the head stepped since: no event, and no split of the plant's period
            if t_e > state["t"]:  # the plant to the event, under the torques held
                if not logged:
                    TAU[k], logged = tau_now, True
                pl.advance_for(t_e - state["t"], tau_now)
                state.update(t=t_e, out=pl.sense(t_e))
            handle(t_e, what, args)
        if not logged:
            TAU[k] = tau_now
        if state["t"] == t_k:  # nothing changed within the period: the central loop's step
            pl.advance(tau_now)
        else:
            pl.advance_for(t_next - state["t"], tau_now)
        ST[k] = state["status"] if state["steps"] or k == 0 else ST[k - 1]  # no step: the status held too
        QDES[k], XHAT[k] = head.desired()
        ZS[k] = [mod.internals()["z"] for mod in mods]
        if k % weight_every == 0:
            W2[k // weight_every] = [mod.internals()["w2"] for mod in mods]
        bar.update()
    wall = time.perf_counter() - t_start
    bar.close()
    counters = [node.counters() for node in (head, *mods)]
    log = {
        "q": Q, "qd": QD, "q_d": QDES, "tau": TAU, "tau_c": TC, "force": F, "x": X, "x_hd": XHD, "x_hat": XHAT,
        "status": ST, "z": ZS, "w2": W2, "x0": x0,
    }  # fmt: skip
    metrics = {
        "kind": b.kind,
        "bitrate_bps": budget.bitrate,
        "latency_s": b.latency_s,
        "jitter_s": b.jitter_s,
        "loss": b.loss,
        "drift_ppm": b.drift_ppm,
        "timeout_s": timeout_s(chain),
        "timeout_periods": timeout_periods(chain),
        "bus_time_per_period_s": budget.bus_time_s,
        "bus_utilisation": budget.utilisation,
        "messages_sent": bus.sent,
        "messages_lost": bus.lost,
        "checksum_rejections": int(sum(c["rx_bad"] for c in counters)),
        "sequence_gaps": int(sum(c["rx_lost"] for c in counters)),
        "module_steps_without_new_target": stats["deadline_steps"],
        "head_steps_on_deadline": stats["head_timer_steps"],
        "max_target_age_periods": stats["max_target_age"],
        "timeouts": int(sum(c["timed_out"] for c in counters)),
        "first_timeout_s": first_timeout[0] if first_timeout else None,
    }
    return log, {"loop_s": wall}, metrics


def modules_loop(
    chain, controller, pl, q0, N: int, noise, weight_every: int, shown, seed: int, precision: str, on, **where
):
    """bus_loop with the chain's node library (compiled once per configuration and precision;
    `controller` "c", or a runtime.modules.Nodes to reuse; `on` its switches), after the checks
    of the layout; `controller` "target": every node on its own emulator (runtime/node_pil.py;
    `where`: its `target` and `work_dir`), stopped when the loop ends, however it ends, and the
    timing gains each node's cost ("target")."""
    from mrmgen.buses import check_fit
    from mrmgen.errors import SimulationInputError
    from mrmgen.runtime.modules import Nodes, cached_node_library
    from mrmgen.runtime.simulation.compiled_plant import CompiledPlant

    if not isinstance(pl, CompiledPlant):
        raise SimulationInputError('controller.layout = "modules" runs on the compiled plant (--plant compiled)')
    if isinstance(controller, Nodes):
        nodes = controller
        nodes.reset(q0)
    elif controller == "c":
        check_fit(chain, precision)  # the messages of a period must fit the sample period on the bus
        nodes = Nodes(cached_node_library(chain, precision), chain, q0, precision)
    elif controller == "target":  # processor in the loop, a processor per node (docs/targets.md)
        from mrmgen.runtime.node_pil import TargetNodes
        from mrmgen.targets import DEFAULT_TARGET

        check_fit(chain, precision)
        nodes = TargetNodes(chain, q0, where.get("target") or DEFAULT_TARGET, precision, where.get("work_dir"))
    else:
        raise SimulationInputError(
            f'controller.layout = "modules" runs the generated module firmware (controller "c" on the host, '
            f'"target" on emulated processors), not {controller!r}'
        )
    try:
        nodes.set_switches(**on)
        log, timing, metrics = bus_loop(pl, nodes, N, noise, weight_every, shown, seed)
        if hasattr(nodes, "cost_summary"):  # on the targets: each node's measured cost
            timing["target"] = nodes.cost_summary()
    finally:
        if controller == "target":  # made here: stop every emulator
            getattr(nodes, "close")()  # noqa: B009 (beyond runtime.modules.Nodes)
    return log, timing, metrics
