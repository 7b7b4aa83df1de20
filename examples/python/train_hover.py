#!/usr/bin/env python3
"""Train a hover-from-a-random-start policy with PPO on quadsim.VecEnv (docs/python.md).

The task: assets/scenarios/envs/hover.yaml (hold (0, 0, 1) for 5 s) from a start dispersed
by 0.3 m per axis, the episode ended beyond 3 m. The action: an autopilot's attitude set
point (thrust_attitude: collective thrust, roll, pitch, yaw rate; normalised to [-1, 1])
held for 50 physics ticks, a 20 Hz policy. The policy: a Gaussian MLP (17-64-64-4, tanh)
whose mean starts at the hover thrust, level; its value function alike; trained by PPO
(clipped objective, GAE, normalised advantages, the time limit's terminal observation
bootstrapping the value, an epoch cut short past a KL of 0.015) in PyTorch on one thread
while the VecEnv's workers have the cores.

Every --eval-every iterations the mean action flies 100 evaluation episodes (seeds
1,000,000 + i, never trained on); training stops when 95 % of them stay within 10 cm of
the set point from t = 3 s to the end, none terminated. It writes, in --out:
  policy.pt            the model's weights (torch.save of its state_dict)
  learning_curve.csv   iteration, env steps, wall time [s], mean episode return, loss,
                       evaluation success rate (on evaluation iterations)
  learning_curve.png   the return against env steps and against wall time, the success
  evaluation.json      the last evaluation: success rate, worst late error [m], terminated
                       episodes, iterations, env steps, wall time [s], whether it reached
  hover.mp4            one evaluation episode through --camera (unless --no-video)
It exits 0 when the criterion was reached, 1 when the iterations ran out first.

Usage: PYTHONPATH=build/python python3 examples/python/train_hover.py [--out DIR]
       [--iterations N] [--envs N] [--steps N] [--threads N] [--seed S] [--eval-every K]
       [--camera PRESET] [--no-video]
"""

import argparse
import csv
import json
import os
import subprocess
import sys
import time

import numpy as np
import torch
from torch import nn

import quadsim
from quadsim import envs

SUCCESS_ERROR_M = 0.1    # the criterion: within 10 cm ...
SUCCESS_AFTER_S = 3.0    # ... from t = 3 s to the episode's end ...
SUCCESS_RATE = 0.95      # ... in 95 % of the evaluation episodes, none terminated
EVAL_EPISODES = 100
EVAL_SEED = 1_000_000
ENV = dict(scenario="scenarios/envs/hover.yaml", action="thrust_attitude", ticks_per_step=50,
           normalize_actions=True, normalize_observations=True, start_dispersion_m=0.3, arena_m=3.0)
GAMMA = 0.95             # a 1 s horizon at 20 Hz
LAMBDA = 0.95
REWARD_SCALE = 10.0      # the env's reward (about -0.01 a step) times this, for the value's scale
INITIAL_STD = 0.15       # exploration, in the normalised action's units
# The normalised observation's components to about unit size: the position error over
# 0.3 m (not arena_m), the velocity over 1 m/s, q_WB as it is, the body rates over 2 rad/s,
# the rotor speed ratios' deviation over 0.1.
OBS_SCALE = [10.0] * 3 + [5.0] * 3 + [1.0] * 4 + [3.0] * 3 + [10.0] * 4


def control_period_s(vec):
    return ENV["ticks_per_step"] * vec.scenario.dt_s


def hover_action():
    """The normalised action that holds the scenario's airframe level at its weight."""
    env = envs.ScenarioEnv(ENV["scenario"], action=ENV["action"])
    low, high = env.action_space.low, env.action_space.high
    spec = quadsim.read_spec(os.path.join(quadsim.ASSET_ROOT, ENV["scenario"]))
    weight_N = spec["airframe.mass_kg"] * np.linalg.norm(spec["world.g_W_m_s2"])
    env.close()
    return 2.0 * (np.array([weight_N, 0.0, 0.0, 0.0]) - low) / (high - low) - 1.0


def mlp(n_in, n_out, hidden=64):
    return nn.Sequential(nn.Linear(n_in, hidden), nn.Tanh(), nn.Linear(hidden, hidden), nn.Tanh(),
                         nn.Linear(hidden, n_out))


class ActorCritic(nn.Module):
    def __init__(self, n_obs=envs.OBSERVATION_SIZE, n_act=4):
        super().__init__()
        self.pi = mlp(n_obs, n_act)
        self.v = mlp(n_obs, 1)
        nn.init.zeros_(self.pi[-1].weight)  # the mean starts at the hover action, everywhere
        nn.init.zeros_(self.pi[-1].bias)
        self.log_std = nn.Parameter(torch.full((n_act,), float(np.log(INITIAL_STD))))
        self.register_buffer("hover", torch.as_tensor(hover_action(), dtype=torch.float32))
        self.register_buffer("obs_scale", torch.as_tensor(OBS_SCALE, dtype=torch.float32))

    def mean(self, obs):
        return self.hover + self.pi(obs * self.obs_scale)

    def dist(self, obs):
        return torch.distributions.Normal(self.mean(obs), self.log_std.exp())

    def value(self, obs):
        return self.v(obs * self.obs_scale).squeeze(-1)


def ppo_update(model, optimizer, batch, epochs=5, minibatches=4, clip=0.2, target_kl=0.015):
    """PPO's clipped surrogate and the value's squared error; an epoch stops at a minibatch
    whose approximate KL to the collecting policy passes 1.5 target_kl (as SB3's does)."""
    obs, act, logp_old, adv, ret = batch
    adv = (adv - adv.mean()) / (adv.std() + 1e-8)
    losses = []
    for _ in range(epochs):
        for idx in torch.randperm(obs.shape[0]).chunk(minibatches):
            d = model.dist(obs[idx])
            log_ratio = d.log_prob(act[idx]).sum(-1) - logp_old[idx]
            ratio = log_ratio.exp()
            with torch.no_grad():
                if ((ratio - 1) - log_ratio).mean().item() > 1.5 * target_kl:
                    return float(np.mean(losses)) if losses else 0.0
            policy_loss = -torch.min(ratio * adv[idx], ratio.clamp(1 - clip, 1 + clip) * adv[idx]).mean()
            value_loss = (model.value(obs[idx]) - ret[idx]).pow(2).mean()
            loss = policy_loss + 0.5 * value_loss
            optimizer.zero_grad()
            loss.backward()
            nn.utils.clip_grad_norm_(model.parameters(), 0.5)
            optimizer.step()
            losses.append(loss.item())
    return float(np.mean(losses))


class Rollouts:
    """Collects `steps` steps of every env of `vec` per call, keeping the last observation
    and each env's running return across calls (as SB3's collect_rollouts does)."""

    def __init__(self, vec, seed):
        self.vec = vec
        self.obs = vec.reset(seed=seed)
        self.running = np.zeros(vec.num_envs)
        self.finished = []  # the env's own returns of the episodes ended so far

    def collect(self, model, steps):
        n = self.vec.num_envs
        obs, act, logp, rew, done, val = [], [], [], [], [], []
        for _ in range(steps):
            o = torch.as_tensor(self.obs, dtype=torch.float32)
            with torch.no_grad():
                d = model.dist(o)
                a = d.sample()
                v = model.value(o)
            self.obs, rewards, dones, infos = self.vec.step(a.numpy().astype(np.float64))
            self.running += rewards
            r = REWARD_SCALE * rewards
            for i in np.flatnonzero(dones):
                if infos[i]["TimeLimit.truncated"]:  # the time limit is no end of the task: bootstrap
                    with torch.no_grad():
                        terminal = torch.as_tensor(infos[i]["terminal_observation"], dtype=torch.float32)
                        r[i] += GAMMA * model.value(terminal).item()
                self.finished.append(float(self.running[i]))
                self.running[i] = 0.0
            obs.append(o)
            act.append(a)
            logp.append(d.log_prob(a).sum(-1))
            rew.append(torch.as_tensor(r, dtype=torch.float32))
            done.append(torch.as_tensor(dones, dtype=torch.float32))
            val.append(v)
        with torch.no_grad():
            next_value = model.value(torch.as_tensor(self.obs, dtype=torch.float32))
        adv = torch.zeros(steps, n)
        gae = torch.zeros(n)
        for t in reversed(range(steps)):
            nonterminal = 1.0 - done[t]
            delta = rew[t] + GAMMA * next_value * nonterminal - val[t]
            gae = delta + GAMMA * LAMBDA * nonterminal * gae
            adv[t] = gae
            next_value = val[t]
        ret = adv + torch.stack(val)
        return (torch.cat(obs), torch.cat(act), torch.cat(logp), adv.reshape(-1), ret.reshape(-1))


def evaluate(model, threads):
    """The mean action over EVAL_EPISODES seeded episodes: (success rate, worst position
    error from SUCCESS_AFTER_S on [m], terminated episodes)."""
    vec = quadsim.VecEnv(EVAL_EPISODES, threads=threads, **ENV)
    obs = vec.reset(seed=EVAL_SEED)
    steps = int(round(vec.scenario.duration_s / control_period_s(vec)))
    late = int(round(SUCCESS_AFTER_S / control_period_s(vec)))
    worst = np.zeros(EVAL_EPISODES)
    alive = np.ones(EVAL_EPISODES, dtype=bool)
    ended = np.zeros(EVAL_EPISODES, dtype=bool)
    for k in range(steps):
        with torch.no_grad():
            action = model.mean(torch.as_tensor(obs, dtype=torch.float32)).numpy().astype(np.float64)
        obs, _, dones, infos = vec.step(action)
        error_m = np.linalg.norm(obs[:, :3], axis=1) * ENV["arena_m"]  # normalised: e_p / arena_m
        for i in np.flatnonzero(dones & ~ended):
            ended[i] = True
            error_m[i] = np.linalg.norm(infos[i]["terminal_observation"][:3]) * ENV["arena_m"]
            alive[i] = infos[i]["episode_end"] == "time_limit"
        if k + 1 >= late:
            worst = np.maximum(worst, np.where(ended & ~dones, 0.0, error_m))
    vec.close()
    success = alive & (worst < SUCCESS_ERROR_M)
    return float(success.mean()), float(worst.max()), int((~alive).sum())


def write_video(model, path, camera):
    """The first evaluation episode through `camera`, at the policy's 20 Hz, by ffmpeg."""
    env = envs.ScenarioEnv(render_mode="rgb_array", camera=camera, **ENV)
    obs, _ = env.reset(seed=EVAL_SEED)
    frames = [env.render()]
    done = False
    while not done:
        with torch.no_grad():
            action = model.mean(torch.as_tensor(obs, dtype=torch.float32)).numpy().astype(np.float64)
        obs, _, terminated, truncated, _ = env.step(action)
        done = terminated or truncated
        frames.append(env.render())
    env.close()
    h, w, _ = frames[0].shape
    fps = 1.0 / (ENV["ticks_per_step"] * env.scenario.dt_s)
    ffmpeg = subprocess.Popen(["ffmpeg", "-loglevel", "error", "-y", "-f", "rawvideo", "-pix_fmt", "rgb24",
                               "-s", f"{w}x{h}", "-r", f"{fps:g}", "-i", "-", "-pix_fmt", "yuv420p",
                               "-c:v", "libx264", path], stdin=subprocess.PIPE)
    for frame in frames:
        ffmpeg.stdin.write(frame.tobytes())
    ffmpeg.stdin.close()
    if ffmpeg.wait() != 0:
        raise RuntimeError(f"ffmpeg could not write {path}")


def plot(rows, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    evaluated = [r for r in rows if r["success"] != ""]
    fig, axes = plt.subplots(1, 2, figsize=(11, 4), constrained_layout=True)
    for ax, key, label in ((axes[0], "env_steps", "env steps"), (axes[1], "wall_s", "wall time [s]")):
        ax.plot([r[key] for r in rows], [r["mean_return"] for r in rows], label="mean episode return")
        ax.set_xlabel(label)
        ax.set_ylabel("mean episode return (env reward)")
        ax.grid(True, alpha=0.3)
        success = ax.twinx()
        success.plot([r[key] for r in evaluated], [100 * r["success"] for r in evaluated], "o-", color="tab:red",
                     label="evaluation success")
        success.set_ylabel("evaluation success [%]")
        success.set_ylim(0, 105)
    fig.suptitle("PPO on quadsim.VecEnv: hover from a 0.3 m dispersed start, attitude set points at 20 Hz")
    fig.savefig(path, dpi=100)
    plt.close(fig)


def write_outputs(out, model, rows, result):
    torch.save(model.state_dict(), os.path.join(out, "policy.pt"))
    with open(os.path.join(out, "learning_curve.csv"), "w", newline="") as f:
        writer = csv.DictWriter(f, fieldnames=list(rows[0]))
        writer.writeheader()
        writer.writerows(rows)
    plot(rows, os.path.join(out, "learning_curve.png"))
    with open(os.path.join(out, "evaluation.json"), "w") as f:
        json.dump(result, f, indent=2)


def train(args):
    """PPO iterations until the evaluation meets the criterion or --iterations ran out:
    (the model, the learning curve's rows, the last evaluation)."""
    torch.manual_seed(args.seed)
    model = ActorCritic()
    optimizer = torch.optim.Adam(model.parameters(), lr=3e-4)
    vec = quadsim.VecEnv(args.envs, threads=args.threads, **ENV)
    rollouts = Rollouts(vec, args.seed)
    rows, result = [], None
    start = time.perf_counter()
    for it in range(1, args.iterations + 1):
        loss = ppo_update(model, optimizer, rollouts.collect(model, args.steps))
        if not np.isfinite(loss):
            raise RuntimeError(f"iteration {it}: the loss is {loss}")
        recent = rollouts.finished[-2 * args.envs:]
        row = {"iteration": it, "env_steps": it * args.envs * args.steps, "wall_s": time.perf_counter() - start,
               "mean_return": float(np.mean(recent)) if recent else float("nan"), "loss": loss, "success": ""}
        rows.append(row)
        if it % args.eval_every and it != args.iterations:
            continue
        success, worst_m, terminated = evaluate(model, args.threads)
        row["success"] = success
        result = {"reached": success >= SUCCESS_RATE, "success_rate": success, "worst_late_error_m": worst_m,
                  "terminated": terminated, "iterations": it, "env_steps": row["env_steps"],
                  "wall_s": time.perf_counter() - start,
                  "criterion": f"{100 * SUCCESS_RATE:.0f} % of {EVAL_EPISODES} episodes within {SUCCESS_ERROR_M} m "
                               f"from t = {SUCCESS_AFTER_S} s, none terminated"}
        print(f"iteration {it}: {row['env_steps']} env steps, {result['wall_s']:.1f} s, return "
              f"{row['mean_return']:.3f}, evaluation {100 * success:.0f} % (worst late error {worst_m:.3f} m, "
              f"{terminated} terminated)", flush=True)
        if result["reached"]:
            break
    vec.close()
    return model, rows, result


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", default="quadsim-out/train_hover")
    parser.add_argument("--iterations", type=int, default=400, help="at most this many PPO iterations")
    parser.add_argument("--envs", type=int, default=64)
    parser.add_argument("--steps", type=int, default=32, help="steps per env per iteration")
    parser.add_argument("--threads", type=int, default=os.cpu_count() or 1)
    parser.add_argument("--eval-every", type=int, default=10)
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--camera", default="cameras/chase_720p.yaml", help="the video's camera preset")
    parser.add_argument("--no-video", action="store_true")
    args = parser.parse_args()
    try:
        os.makedirs(args.out, exist_ok=True)
    except OSError as e:
        sys.exit(f"train_hover: cannot write {args.out}: {e.strerror}")
    torch.set_num_threads(1)  # the VecEnv's workers have the cores
    model, rows, result = train(args)
    write_outputs(args.out, model, rows, result)
    if not args.no_video:
        write_video(model, os.path.join(args.out, "hover.mp4"), args.camera)
    print(json.dumps(result))
    return 0 if result["reached"] else 1


if __name__ == "__main__":
    sys.exit(main())
