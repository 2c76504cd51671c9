"""Terrain-parameter filter of the paper ("Filtering Terrain Parameters", after Lee et al. 2020).

Each tile (terrain type, level) is a terrain parameter c_T. Its fitness is the policy's mean
success score nu when that lies inside (t_l, t_h), else 0: the filter drops too easy and too
hard parameters. Unseen levels open once the level below them is no longer too hard. Mastered
ones keep a small probability so that they are not forgotten, and too hard ones one as well,
so that their estimate follows the policy (a level opens on the estimate of the one below it,
which only episodes played there update). nu = 1 for a step whose velocity
tracking error is below 20 % of the commanded speed.
"""

from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class CurriculumConfig:
    # The paper gives no values. nu counts every command, and lateral and sharp-turn commands
    # fail the 20 % criterion even on flat ground: level 0 of every type scored 0.3-0.56, so
    # with Lee et al.'s t_l = 0.5 almost no level ever opened (third sitting). The band sits
    # where flat ground is scored instead.
    t_low: float = 0.25
    t_high: float = 0.8
    ema: float = 0.2  # weight of a new episode in a tile's success estimate
    mastered_weight: float = 0.1
    # An open tile whose estimate is <= t_low. With exploration alone (5 % of the resets over
    # 60 open tiles, 0.08 % each) the stairs_up levels of 8.3-11.7 cm risers sat at
    # 0.12-0.27 in every teacher from the sixteenth sitting until this weight (twenty-fifth),
    # and no level above 11.7 cm ever opened: the stages hardly trained on the stairs that the
    # bench falls on.
    too_hard_weight: float = 0.1
    exploration: float = 0.05  # probability of a uniformly drawn open tile
    # Finished episodes on the flat tile before any other tile opens (~85 PPO iterations).
    # Without it, terrain levels opened within 30 iterations while 65 % of the episodes still
    # ended in a fall, and every teacher lost the turning of its feed-forward prior then. On
    # flat ground alone a teacher lost it as well (docs/llc.md, "Training"): the warm-up only
    # keeps the first, clumsiest iterations off the terrain tiles.
    flat_warmup_episodes: int = 5000
    # Share of the resets, past the warm-up, drawn onto the flat column (its open levels,
    # uniformly) on top of the filter's own. Flat ground is the only ground that charges the
    # driving costs (unprompted_stepping, wheel_split, idle_leg_power), and the filter gave it
    # 19 % of the resets: stages from the committed teacher drifted to split wheel targets and
    # 35 W of leg power at 1.5 m/s within 30-100 iterations (COT 0.114 -> 0.149), although
    # that cruise earned 5.08 training reward per step against the committed 5.76 (docs/llc.md,
    # twenty-eighth sitting). Off by default: the committed pair trained without it, and the
    # two stages with 0.25 held the leg power but drove 1.56-1.65 m/s for 1.5.
    flat_share: float = 0.0
    # Share of the resets, past the warm-up, drawn onto the stairs columns on top of the
    # filter's own, spread over their tiles by the filter's weights (unlike the flat share:
    # stair levels differ, flat ones do not). The filter gave the stairs 10 % of the resets,
    # their levels of 8-12 cm risers 1.5 % together, and 11 of the committed student's 23
    # falls in 600 bench episodes came on stairs (thirty-fourth sitting). Off by default.
    stairs_share: float = 0.0
    # Share drawn onto the step columns alike. Six of the forty-eighth sitting's student's seven
    # falls in 600 came on step tiles at commands of 2 m/s or more, and its told teacher fell
    # there as often (forty-ninth sitting). Off by default.
    steps_share: float = 0.0

    def drawn_shares(self) -> float:
        return self.flat_share + self.stairs_share + self.steps_share


class TerrainCurriculum:
    def __init__(self, num_types: int, num_levels: int, config: CurriculumConfig | None = None,
                 seed: int = 0, stairs_columns: tuple[int, ...] = (),
                 steps_columns: tuple[int, ...] = ()):
        self.cfg = config or CurriculumConfig()
        if self.cfg.drawn_shares() > 1.0:
            raise ValueError(f"flat share {self.cfg.flat_share}, stairs share "
                             f"{self.cfg.stairs_share} and steps share "
                             f"{self.cfg.steps_share}: together at most 1")
        self.stairs_columns = list(stairs_columns)
        self.steps_columns = list(steps_columns)
        self.success = np.full((num_types, num_levels), np.nan)
        self.rng = np.random.default_rng(seed)
        self.episodes = 0  # finished episodes folded in so far

    def warming_up(self) -> bool:
        return self.episodes < self.cfg.flat_warmup_episodes

    def open_tiles(self) -> np.ndarray:
        """Level 0 is always open; level l opens once level l-1 is not too hard. During the
        warm-up only the first tile (flat, level 0) is open."""
        if self.warming_up():
            only_flat = np.zeros(self.success.shape, bool)
            only_flat[0, 0] = True
            return only_flat
        below_ok = np.nan_to_num(self.success[:, :-1], nan=-1.0) >= self.cfg.t_low
        return np.concatenate([np.ones((self.success.shape[0], 1), bool), below_ok], axis=1)

    def weights(self) -> np.ndarray:
        """Sampling weights of every tile: the Minimal-Criterion fitness, with exploration."""
        s, cfg = self.success, self.cfg
        inside = (s > cfg.t_low) & (s < cfg.t_high)
        fitness = np.where(inside, s, 0.0)
        open_ = self.open_tiles()
        fresh = open_ & np.isnan(s)  # unseen but reachable: try them
        mastered = np.nan_to_num(s) >= cfg.t_high
        too_hard = np.nan_to_num(s, nan=1.0) <= cfg.t_low
        w = (fitness + fresh * 1.0 + mastered * cfg.mastered_weight
             + too_hard * cfg.too_hard_weight) * open_
        if w.sum() == 0:  # everything too hard: fall back to the easiest open level
            w[:, 0] = open_[:, 0]
        return w

    def probabilities(self) -> np.ndarray:
        """(types, levels) probability of each tile for a reset: the filter's weights, with
        exploration over the open tiles and, past the warm-up, `flat_share` on the flat column
        and `stairs_share` / `steps_share` on the stairs / step columns."""
        w, open_, cfg = self.weights(), self.open_tiles(), self.cfg
        p = (1 - cfg.exploration) * w / w.sum() + cfg.exploration * open_ / open_.sum()
        if self.warming_up():
            return p
        flat = np.zeros_like(p)
        flat[0] = open_[0] / open_[0].sum()
        drawn = [(cfg.flat_share, flat)]
        for share, columns in ((cfg.stairs_share, self.stairs_columns),
                               (cfg.steps_share, self.steps_columns)):
            group = np.zeros_like(p)
            group[columns] = w[columns]
            # a terrain without these columns, or all of them at weight 0: the share stays
            # with the filter
            if share > 0.0 and group.sum() > 0.0:
                drawn.append((share, group / group.sum()))
        return (1 - sum(share for share, _ in drawn)) * p + sum(share * d for share, d in drawn)

    def sample(self, n: int) -> tuple[np.ndarray, np.ndarray]:
        """(types, levels) for n resets."""
        p = self.probabilities()
        tiles = self.rng.choice(p.size, size=n, p=p.ravel())
        return np.unravel_index(tiles, p.shape)

    def update(self, types: np.ndarray, levels: np.ndarray, scores: np.ndarray) -> None:
        """Fold finished episodes' mean success scores into their tiles' estimates."""
        self.episodes += len(scores)
        for t, lvl, score in zip(types, levels, scores, strict=True):
            old = self.success[t, lvl]
            self.success[t, lvl] = score if np.isnan(old) else (
                (1 - self.cfg.ema) * old + self.cfg.ema * score)

    def state(self) -> dict:
        """The success table, -1 for unseen tiles (JSON has no NaN)."""
        return {"success": np.nan_to_num(self.success, nan=-1.0).round(3).tolist(),
                "episodes": self.episodes}

    def load_state(self, state: dict) -> None:
        success = np.asarray(state["success"], float)
        if success.shape != self.success.shape:
            raise ValueError(f"curriculum state of shape {success.shape}, terrain has "
                             f"{self.success.shape} (types x levels)")
        self.success = np.where(success < 0, np.nan, success)
        # states written before the warm-up existed come from runs past it
        self.episodes = int(state.get("episodes", self.cfg.flat_warmup_episodes))
