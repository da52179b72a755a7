"""baxter_core_msgs: the definitions hrc_tree builds (or a lab's Baxter SDK) are Rethink's, to the md5."""

import pytest

msg = pytest.importorskip("baxter_core_msgs.msg")
srv = pytest.importorskip("baxter_core_msgs.srv")

# Rethink's baxter_common 1.2.0
RETHINK_MD5 = {
    "JointCommand": "19bfec8434dd568ab3c633d187c36f2e",
    "EndpointState": "44bea01d596ff699fa1447bec34167ac",
    "EndEffectorCommand": "c003234e90416f2ca02ac7837c42cbb7",
    "EndEffectorState": "ade777f069d738595bc19e246b8ec7a0",
    "EndEffectorProperties": "21b83773ab9a35216d11e427573c76cc",
    "AssemblyState": "356d9dd237ce73b2667da9235f541933",
    "HeadPanCommand": "23b8a3f4b7ee9de7099d029e57660a8c",
    "HeadState": "71c43b264307205358e7e49be5601348",
}


@pytest.mark.parametrize("name", sorted(RETHINK_MD5))
def test_each_message_has_rethinks_md5sum(name):
    assert getattr(msg, name)._md5sum == RETHINK_MD5[name]


def test_the_ik_service_has_rethinks_md5sum():
    assert srv.SolvePositionIK._md5sum == "18cc92fd96853eb10b34de0b5c7d3cba"


def test_the_constants_carry_rethinks_values():
    assert (msg.JointCommand.POSITION_MODE, msg.JointCommand.VELOCITY_MODE, msg.JointCommand.TORQUE_MODE,
            msg.JointCommand.RAW_POSITION_MODE) == (1, 2, 3, 4)
    assert msg.EndEffectorCommand.CMD_GO == "go" and msg.EndEffectorCommand.CMD_CLEAR_CALIBRATION == "clear_calibration"
    assert (msg.EndEffectorState.STATE_UNKNOWN, msg.EndEffectorState.POSITION_OPEN) == (2, 100.0)
    assert msg.EndEffectorProperties.ELECTRIC_GRIPPER == 2
    assert (msg.AssemblyState.ESTOP_BUTTON_RELEASED, msg.AssemblyState.ESTOP_SOURCE_BRAIN) == (3, 4)
    assert msg.HeadPanCommand.REQUEST_PAN_VOID == 2
    assert (srv.SolvePositionIKRequest.SEED_CURRENT, srv.SolvePositionIKResponse.RESULT_INVALID) == (2, 0)
