"""Shot accounting seen by an independent ROS 2 client (Eclipse Cyclone DDS,
loopback only): every trigger the rig accepts must end in exactly one
`done` or `failed`, no shot id may appear twice, refusals carry NO_SHOT.

Modes (one JSON line on stdout):
  account   interleaves service and topic triggers, out-of-range requests,
            a lowered head energy (set_parameters, Cyclone mapping) while a
            shot above it waits, and a burst, then waits for every ending.
  stop      fires 4 shots and writes the marker file argv[2] when they are
            accepted; the caller stops the rig; every shot must still end.
  one       fires one shot and reports its id (a restarted rig's ids).
"""

import json
import os
import sys
import time
from dataclasses import dataclass

sys.path.insert(0, os.path.dirname(__file__))
from peer import (  # noqa: E402
    DataReader, DataWriter, DomainParticipant, FireRequest, FireResponse, FireTrigger, IdlStruct,
    LaserPulse, ParameterValue, Policy, Qos, ShellVelocities, TargetStatus, Topic, float64, int64,
    sequence, uint64,
)

NO_SHOT = 0
ENDINGS = ("done", "failed")


@dataclass
class Parameter(IdlStruct, typename="rcl_interfaces::msg::dds_::Parameter_"):
    name: str
    value: ParameterValue


@dataclass
class SetParametersRequest(IdlStruct, typename="rcl_interfaces::srv::dds_::SetParameters_Request_"):
    client_guid: uint64
    seq: int64
    parameters: sequence[Parameter]


@dataclass
class SetParametersResult(IdlStruct, typename="rcl_interfaces::msg::dds_::SetParametersResult_"):
    successful: bool
    reason: str


@dataclass
class SetParametersResponse(IdlStruct, typename="rcl_interfaces::srv::dds_::SetParameters_Response_"):
    client_guid: uint64
    seq: int64
    results: sequence[SetParametersResult]


def valid(sample):
    """A sample with data (a writer that leaves sends one without)."""
    info = getattr(sample, "sample_info", None)
    return info is None or info.valid_data


def out(**kw):
    print(json.dumps(kw))
    sys.stdout.flush()


class Client:
    """The rig's topics and services, as a control program sees them."""

    def __init__(self, domain):
        qos = Qos(Policy.Reliability.Reliable(0), Policy.Durability.Volatile, Policy.History.KeepLast(1000))
        sqos = Qos(Policy.Reliability.Reliable(0), Policy.Durability.Volatile, Policy.History.KeepLast(1024))
        dp = DomainParticipant(domain)
        self.trig = DataWriter(dp, Topic(dp, "rt/rig/laser/trigger", FireTrigger, qos=qos), qos=qos)
        # The rig keeps its shot statuses for late readers (transient local):
        # a status written before this reader matched its writer still comes.
        squos = Qos(Policy.Reliability.Reliable(0), Policy.Durability.TransientLocal, Policy.History.KeepLast(1000))
        self.status = DataReader(dp, Topic(dp, "rt/rig/target/status", TargetStatus, qos=squos), qos=squos)
        self.pulses = DataReader(dp, Topic(dp, "rt/rig/laser/pulse", LaserPulse, qos=qos), qos=qos)
        self.shells = DataReader(dp, Topic(dp, "rt/rig/target/shells", ShellVelocities, qos=qos), qos=qos)
        self.req = DataWriter(dp, Topic(dp, "rq/rig/laser/fireRequest", FireRequest, qos=sqos), qos=sqos)
        self.rep = DataReader(dp, Topic(dp, "rr/rig/laser/fireReply", FireResponse, qos=sqos), qos=sqos)
        self.preq = DataWriter(dp, Topic(dp, "rq/rig/laser/set_parametersRequest", SetParametersRequest, qos=sqos), qos=sqos)
        self.prep = DataReader(dp, Topic(dp, "rr/rig/laser/set_parametersReply", SetParametersResponse, qos=sqos), qos=sqos)
        self.seq = 0
        self.t0 = time.time()
        self.pulse_times = {}
        self.replies = {}
        self.statuses = []
        self.pulse_ids = []
        self.shell_ids = []
        self.param_replies = {}
        end = time.time() + 30
        while not (self.trig.get_matched_subscriptions() and self.req.get_matched_subscriptions()
                   and self.rep.get_matched_publications() and self.status.get_matched_publications()
                   and self.pulses.get_matched_publications() and self.shells.get_matched_publications()):
            if time.time() > end:
                out(ok=False, error="rig endpoints did not match within 30 s")
                sys.exit(1)
            time.sleep(0.05)
        # Matching is asymmetric: this reader can list a writer before the
        # writer has matched it, and a volatile pulse sent in between is
        # lost. Give the rig's writers time to match too (under the suite's
        # load 0.5 s once lost the first pulse of the standalone nodes).
        time.sleep(1.5)

    def poll(self):
        now = time.time() - self.t0
        for p in [x for x in self.pulses.read(N=1000) if valid(x)]:
            self.pulse_times.setdefault(p.shot_id, now)
        for r in filter(valid, self.rep.take(N=1000)):
            if r.client_guid == 0xACC:
                self.replies[r.seq] = r
        for p in filter(valid, self.prep.take(N=100)):
            if p.client_guid == 0xACC:
                self.param_replies[p.seq] = p
        self.statuses += [(s.shot_id, s.state, s.message) for s in filter(valid, self.status.take(N=1000))]
        self.pulse_ids += [p.shot_id for p in filter(valid, self.pulses.take(N=1000))]
        self.shell_ids += [s.shot_id for s in filter(valid, self.shells.take(N=1000))]

    def fire(self, energy_j):
        """Send a Fire request; its sequence number."""
        self.seq += 1
        self.req.write(FireRequest(client_guid=0xACC, seq=self.seq, energy_j=energy_j))
        return self.seq

    def reply(self, seq, timeout_s=20):
        end = time.time() + timeout_s
        while seq not in self.replies and time.time() < end:
            self.poll()
            time.sleep(0.01)
        return self.replies.get(seq)

    def set_head_energy(self, energy_j):
        self.seq += 1
        p = Parameter(name="head_energy_j", value=ParameterValue(
            type=3, bool_value=False, integer_value=0, double_value=energy_j, string_value="",
            byte_array_value=[], bool_array_value=[], integer_array_value=[], double_array_value=[],
            string_array_value=[]))
        self.preq.write(SetParametersRequest(client_guid=0xACC, seq=self.seq, parameters=[p]))
        end = time.time() + 20
        while self.seq not in self.param_replies and time.time() < end:
            self.poll()
            time.sleep(0.01)
        r = self.param_replies.get(self.seq)
        return r is not None and len(r.results) == 1 and r.results[0].successful

    def accepted_ids(self):
        return [i for i, st, _ in self.statuses if st == "accepted"]

    def open_ids(self):
        ended = {i for i, st, _ in self.statuses if st in ENDINGS}
        return [i for i in self.accepted_ids() if i not in ended]

    def wait_for_endings(self, timeout_s, expected=()):
        """Until every accepted shot seen on the status topic, and every id in
        `expected` (accepted by a Fire reply, whose statuses may still be on
        their way), has ended."""
        end = time.time() + timeout_s
        while time.time() < end:
            self.poll()
            ended = {i for i, st, _ in self.statuses if st in ENDINGS}
            if self.accepted_ids() and not self.open_ids() and all(i in ended for i in expected):
                time.sleep(0.5)
                self.poll()
                return True
            time.sleep(0.05)
        return False

    def verdict(self):
        """What the accounting checks read: per accepted id, its endings."""
        endings = {}
        for i, st, msg in self.statuses:
            if st in ENDINGS:
                endings.setdefault(i, []).append([st, msg])
        accepted = self.accepted_ids()
        return {
            "accepted": accepted,
            "endings": {str(k): v for k, v in endings.items()},
            "refused_status_ids": sorted({i for i, st, _ in self.statuses if st == "refused"}),
            "refused_messages": [m for _, st, m in self.statuses if st == "refused"],
            "pulse_ids": self.pulse_ids,
            "shell_ids": self.shell_ids,
            "open": self.open_ids(),
        }


def account(c):
    replies = {}
    # Three shots by service, and a shot above the head energy that the
    # laser will soon have: queued behind them, it must fail, not vanish.
    seqs = [c.fire(1.0e-3) for _ in range(3)]
    high = c.fire(1.5e-3)
    replies["first"] = [c.reply(s) for s in seqs]
    replies["high"] = c.reply(high)
    lowered = c.set_head_energy(1.0e-3)
    t_lowered = time.time() - c.t0
    # Refused now with the live range, by service and by topic.
    replies["above_live"] = c.reply(c.fire(1.5e-3))
    c.trig.write(FireTrigger(energy_j=1.5e-3))
    replies["out_of_range"] = c.reply(c.fire(5.0e-3))
    c.trig.write(FireTrigger(energy_j=-1.0))
    c.trig.write(FireTrigger(energy_j=0.9e-3))
    # The head energy goes back up only once the high shot has ended (it
    # must have been tried with the lowered one).
    high_id = replies["high"].shot_id if replies["high"] else None
    end = time.time() + 60
    while time.time() < end and not any(i == high_id and st in ENDINGS for i, st, _ in c.statuses):
        c.poll()
        time.sleep(0.02)
    raised = c.set_head_energy(1.66e-3)
    # A burst: some accepted, the rest refused busy, none lost.
    burst = [c.fire(1.0e-3) for _ in range(20)]
    replies["burst"] = [c.reply(s) for s in burst]
    ok = c.wait_for_endings(150)
    v = c.verdict()

    def rep(r):
        return None if r is None else {"accepted": r.accepted, "shot_id": r.shot_id, "message": r.message}

    out(ok=ok, lowered=lowered, raised=raised, t_lowered=t_lowered, pulse_times=c.pulse_times,
        replies={k: ([rep(r) for r in x] if isinstance(x, list) else rep(x)) for k, x in replies.items()}, **v)


def stop(c, marker):
    seqs = [c.fire(1.0e-3) for _ in range(4)]
    ids = [c.reply(s).shot_id for s in seqs]
    with open(marker, "w") as f:
        f.write(json.dumps(ids))
    ok = c.wait_for_endings(40, expected=[i for i in ids if i])
    out(ok=ok, fired=ids, **c.verdict())


def one(c):
    r = c.reply(c.fire(1.0e-3))
    ok = c.wait_for_endings(60)
    out(ok=ok and r is not None and r.accepted, shot_id=r.shot_id if r else None, **c.verdict())


def main():
    c = Client(int(os.environ.get("ROS_DOMAIN_ID", "0")))
    mode = sys.argv[1]
    if mode == "account":
        account(c)
    elif mode == "stop":
        stop(c, sys.argv[2])
    elif mode == "one":
        one(c)
    time.sleep(0.3)


if __name__ == "__main__":
    main()
