"""ROS 2 conventions seen by an independent Cyclone DDS client (loopback
only). One JSON line on stdout.

  malformed_trigger  sends two FireTrigger samples too short to decode and
                     collects the rig's /rosout lines (rcl_interfaces/Log)
                     for 10 s.
  count SECONDS      subscribes to the pulses and shells before a replay
                     starts and counts what arrives in SECONDS.
"""

import json
import os
import sys
import time
from dataclasses import dataclass

sys.path.insert(0, os.path.dirname(__file__))
from peer import (  # noqa: E402
    DataReader, DataWriter, DomainParticipant, IdlStruct, LaserPulse, Policy, Qos, ShellVelocities,
    Time, Topic, uint8, uint32,
)


@dataclass
class Log(IdlStruct, typename="rcl_interfaces::msg::dds_::Log_"):
    stamp: Time
    level: uint8
    name: str
    msg: str
    file: str
    function: str
    line: uint32


@dataclass
class TruncatedTrigger(IdlStruct, typename="droplet_rig_msgs::msg::dds_::FireTrigger_"):
    """A FireTrigger cut short: one byte where a float64 belongs."""
    energy: uint8


QOS = Qos(Policy.Reliability.Reliable(0), Policy.Durability.Volatile, Policy.History.KeepLast(100))


def wait_matched(pred, what, timeout_s=30):
    end = time.time() + timeout_s
    while not pred():
        if time.time() > end:
            print(json.dumps({"ok": False, "error": f"{what} did not match"}))
            sys.exit(1)
        time.sleep(0.05)


MALFORMED = 20


def malformed_trigger(dp):
    # rcl's /rosout profile (transient local, keep last 1000), as a ROS tool
    # subscribes: lines written before the writer has matched this reader
    # still arrive.
    rosout_qos = Qos(Policy.Reliability.Reliable(0), Policy.Durability.TransientLocal, Policy.History.KeepLast(1000))
    rosout = DataReader(dp, Topic(dp, "rt/rosout", Log, qos=rosout_qos), qos=rosout_qos)
    w = DataWriter(dp, Topic(dp, "rt/rig/laser/trigger", TruncatedTrigger, qos=QOS), qos=QOS)
    wait_matched(lambda: w.get_matched_subscriptions() and rosout.get_matched_publications(), "trigger and /rosout")
    time.sleep(0.5)
    # A burst, back to back: a /rosout writer that keeps fewer lines than
    # this replaces some before the reader has them.
    for _ in range(MALFORMED):
        w.write(TruncatedTrigger(energy=7))
    lines = []
    end = time.time() + 10
    while time.time() < end and sum("malformed FireTrigger" in m for _, _, m in lines) < MALFORMED:
        lines += [(s.name, s.level, s.msg) for s in rosout.take(N=100)]
        time.sleep(0.05)
    print(json.dumps({"ok": True, "rosout": lines}))


def count(dp, seconds):
    pulses = DataReader(dp, Topic(dp, "rt/rig/laser/pulse", LaserPulse, qos=QOS), qos=QOS)
    shells = DataReader(dp, Topic(dp, "rt/rig/target/shells", ShellVelocities, qos=QOS), qos=QOS)
    print(json.dumps({"ready": True}))
    sys.stdout.flush()
    n = {"pulses": 0, "shells": 0}
    end = time.time() + seconds
    while time.time() < end:
        # A writer that leaves sends an invalid sample (no data): not a message.
        n["pulses"] += sum(1 for x in pulses.take(N=100) if x.sample_info.valid_data)
        n["shells"] += sum(1 for x in shells.take(N=100) if x.sample_info.valid_data)
        time.sleep(0.02)
    print(json.dumps({"ok": True, **n}))


def main():
    dp = DomainParticipant(int(os.environ.get("ROS_DOMAIN_ID", "0")))
    if sys.argv[1] == "malformed_trigger":
        malformed_trigger(dp)
    elif sys.argv[1] == "count":
        count(dp, float(sys.argv[2]))


if __name__ == "__main__":
    main()
