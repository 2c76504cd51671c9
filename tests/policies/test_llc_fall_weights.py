"""The fall weighting of the student's action loss (policies/llc/distillation.py), by hand."""

import pytest
import torch
from rsl_rl.models import MLPModel
from rsl_rl.storage import RolloutStorage
from tensordict import TensorDict

from policies.llc.distillation import (
    StudentDistillation,
    fall_weights,
    steps_to_own_fall,
    weighted_action_loss,
)


def test_steps_to_a_fall_count_back_from_it_and_stop_at_another_end():
    # robot 0 falls at step 3; robot 1 times out at step 1 and falls at step 4;
    # robot 2 never falls; robot 3 falls at step 0 and again at step 4
    falls = torch.zeros(5, 4, dtype=torch.bool)
    falls[3, 0] = falls[4, 1] = falls[0, 3] = falls[4, 3] = True
    dones = falls.clone()
    dones[1, 1] = True  # the time-out
    ahead = steps_to_own_fall(falls, dones)
    assert ahead[:, 0].tolist() == [3, 2, 1, 0, -1]  # nothing after the fall in this rollout
    assert ahead[:, 1].tolist() == [-1, -1, 2, 1, 0]  # the time-out ends the first episode
    assert ahead[:, 2].tolist() == [-1] * 5
    assert ahead[:, 3].tolist() == [0, 3, 2, 1, 0]


def test_weights_cover_the_horizon_before_a_fall():
    falls = torch.zeros(5, 2, dtype=torch.bool)
    falls[3, 0] = True
    w = fall_weights(falls, falls, horizon=2, weight=4.0)
    # steps 2 and 3 are within two steps of robot 0's fall (0 and 1 steps ahead)
    assert w[:, 0].tolist() == [1.0, 1.0, 5.0, 5.0, 1.0]
    assert w[:, 1].tolist() == [1.0] * 5
    assert fall_weights(falls, falls, horizon=2, weight=0.0).eq(1.0).all()


def test_weighted_loss_by_hand():
    actions = torch.tensor([[1.0, 1.0], [0.0, 0.0]])
    labels = torch.tensor([[0.0, 2.0], [0.0, 1.0]])  # squared errors per robot: 1, 0.5
    ones = torch.ones(2)
    assert torch.isclose(weighted_action_loss(actions, labels, ones, 1.0),
                         torch.nn.functional.mse_loss(actions, labels))
    # robot 1 weighs 3 in a rollout of mean weight 2: (1 * 1 + 3 * 0.5) / 2 robots / 2
    loss = weighted_action_loss(actions, labels, torch.tensor([1.0, 3.0]), 2.0)
    assert torch.isclose(loss, torch.tensor(0.625))


def test_the_update_weighs_the_steps_before_a_fall_not_a_time_out():
    # a student MLP and a teacher MLP on one observation; two robots, three steps: robot 0's
    # last step ends in a fall, robot 1's in a time-out
    obs = TensorDict({"x": torch.zeros(2, 1)}, batch_size=[2])
    student, teacher = (MLPModel(obs, {"policy": ["x"]}, "policy", 1, hidden_dims=[4])
                        for _ in range(2))
    storage = RolloutStorage("distillation", 2, 3, obs, (1,))
    alg = StudentDistillation(student, teacher, storage, fall_weight=3.0, fall_horizon=2,
                              gradient_length=3)
    for t in range(3):
        alg.act(obs)
        done = torch.tensor([t == 2, t == 2])
        alg.process_env_step(obs, torch.zeros(2), done, {"time_outs": torch.tensor([False, True])})
    assert alg.falls.tolist() == [[False, False], [False, False], [True, False]]
    losses = alg.update()
    # steps 1 and 2 of robot 0 (of six samples) weigh 4
    assert losses["fall_weighted_samples"] == pytest.approx(2 / 6)
