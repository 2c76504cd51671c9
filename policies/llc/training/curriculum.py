"""Terrain-parameter filter of the paper ("Filtering Terrain Parameters", after Lee et al. 2020).

Each tile (terrain type, level) is a terrain parameter c_T. Its fitness is the policy's mean
success score nu when that lies inside (t_l, t_h), else 0: the filter drops too easy and too
hard parameters. Unseen levels open once the level below them is no longer too hard. Mastered
ones keep a small probability so that they are not forgotten, and too hard ones one as well,
so that their estimate follows the policy (a level opens on the estimate of the one below it,
which only episodes played there update). nu = 1 for a step whose velocity
tracking error is below 20 % of the commanded speed.
"""

import numpy as np

from policies.llc.training.recipe import CurriculumConfig


class TerrainCurriculum:
    def __init__(self, num_types: int, num_levels: int, config: CurriculumConfig | None = None,
                 seed: int = 0, stairs_columns: tuple[int, ...] = ()):
        self.cfg = config or CurriculumConfig()
        if self.cfg.drawn_shares() > 1.0:
            raise ValueError(f"flat share {self.cfg.flat_share} and stairs share "
                             f"{self.cfg.stairs_share}: together at most 1")
        self.stairs_columns = list(stairs_columns)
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
        and `stairs_share` on the stairs columns."""
        w, open_, cfg = self.weights(), self.open_tiles(), self.cfg
        p = (1 - cfg.exploration) * w / w.sum() + cfg.exploration * open_ / open_.sum()
        if self.warming_up():
            return p
        flat = np.zeros_like(p)
        flat[0] = open_[0] / open_[0].sum()
        drawn = [(cfg.flat_share, flat)]
        stairs = np.zeros_like(p)
        stairs[self.stairs_columns] = w[self.stairs_columns]
        # a terrain without stairs columns, or all of them at weight 0: the share stays with
        # the filter
        if cfg.stairs_share > 0.0 and stairs.sum() > 0.0:
            drawn.append((cfg.stairs_share, stairs / stairs.sum()))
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
