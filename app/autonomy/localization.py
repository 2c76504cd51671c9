"""LiDAR localization against the prescan, on KISS-ICP, with a health signal.

Per scan (`Localizer.update`): prior = last estimate x odometry increment; deskew the sweep
with the odometry motion (`kiss_icp.preprocess`); downsample; register against the prescan
(`kiss_icp.registration`, the prescan loaded once into a `VoxelHashMap` and never updated);
judge the result (`assess`, on raw points at the sensor's own density): inlier fitness,
point-to-plane RMSE, and degeneracy, the smallest eigenvalue of the translation block of the
point-to-plane Hessian per inlier, computed with the prescan's normals (about 0.2 in open
squares, 0.08-0.1 in street canyons, 0.03 in the default site's 2.5 m arcade).

Statuses: OK; DEGENERATE(direction): the scan barely constrains the position along
`direction`, so that component leans on odometry (a scalar Kalman update that weighs the
prior's uncertainty against the information the registration's own correspondences carry
along it: none in a closed corridor, so odometry alone) and the others come from the scan;
LOST after `max_rejections` scans in a row were rejected (a correction beyond the gate, which
follows the prior's uncertainty, or fitness too low), after which every scan tries
registrations on a grid around the dead-reckoned pose until one fits.
"""

import enum
import time
from collections import deque
from dataclasses import dataclass, field

import numpy as np
from kiss_icp.mapping import VoxelHashMap
from kiss_icp.preprocess import Preprocessor
from kiss_icp.registration import Registration
from kiss_icp.voxelization import voxel_down_sample
from pydantic import BaseModel
from scipy.spatial import cKDTree
from scipy.spatial.transform import Rotation

from app.autonomy.odometry import OdometryIncrement, se3


class LocalizerConfig(BaseModel):
    map_sample: float = 0.2
    """m: the prescan becomes one point per voxel of this size (the centroid, with a normal)."""
    map_voxel_size: float = 0.5
    """m: voxel of the KISS-ICP map (correspondences are searched in the 27 around a point)."""
    max_points_per_voxel: int = 12
    scan_voxel_size: float = 0.6
    """m: each scan is thinned to one point per voxel of this size before registration..."""
    max_points: int = 800
    """...and then to at most this many points, evenly picked (the time budget)."""
    min_range: float = 0.6
    max_range: float = 100.0
    """m: the VLP-16's range. Cropping at 60 m cut the far facades that pin a street canyon
    along its axis (degeneracy 0.08 instead of 0.12 in the default site's x = 7 m street)."""
    max_iterations: int = 3
    """KISS-ICP iterations per scan (the odometry prior is close; refinement follows)."""
    convergence: float = 1e-3
    threads: int = 1
    max_correspondence: float = 0.6
    """m: correspondences farther than this are ignored while tracking."""
    kernel: float = 0.15
    """m: scale of the robust (Geman-McClure) kernel while tracking."""
    refine_iterations: int = 2
    """point-to-plane Gauss-Newton steps after KISS-ICP."""
    refine_distance: float = 0.3
    refine_kernel: float = 0.1
    inlier_distance: float = 0.2
    """m: a scan point within this of the prescan surface counts as an inlier."""
    health_points: int = 1500
    """raw scan points (random, at the sensor's own density) on which health is judged."""
    min_fitness: float = 0.6
    fitness_drop: float = 0.8
    """a scan is rejected when its fitness falls below this fraction of the recent average."""
    degeneracy_threshold: float = 0.07
    """below it a scan is degenerate. On the default site's bench route the arcade's
    interior reads 0.02-0.05 and the open streets 0.08 and more (canyons along flat
    facades 0.08-0.10, squares 0.2): 0.1 flagged 4 % of the open-street scans."""
    degeneracy_window: int = 3
    """the status judges the median degeneracy of this many scans. Entering the arcade the
    degeneracy ramps down through the threshold over ~2 m (0.19 -> 0.05), and scans near it
    read within a few thousandths of it: judged one by one, a 5 % noise on the degeneracy
    (the random health sample, another machine's arithmetic) moved the flagged share of the
    arcade from 0.93 down to 0.885 (200 perturbed replays of the bench's scans); the median
    of 3 at 0.07 keeps it at 0.915-0.93 with at most 1.4 % of open-street scans flagged."""
    degenerate_hold_scans: int = 15
    """the DEGENERATE status holds for this many scans after the last degenerate one (1.5 s
    at 10 Hz): leaving a corridor, the position along its axis carried by odometry is confirmed
    by 1.5 s of well-constrained scans before the flag clears, and the flag does not
    flicker at the corridor's mouth. Only the status holds: those scans correct fully."""
    independent_fraction: float = 0.05
    """share of the scan's planar inliers counted as independent measurements when weighing
    the scan against odometry along a weak direction (residuals are correlated)."""
    information_floor: float = 0.02
    """per inlier: what noisy normals give any direction; information below it counts as none."""
    fix_std: float = 0.01
    """m: position uncertainty after a well-constrained scan."""
    max_correction_m: float = 0.3
    """m: largest correction of the odometry prior accepted from one scan..."""
    correction_floor_m: float = 0.05
    correction_sigmas: float = 5.0
    """...and below that, at most floor + sigmas x the prior's position uncertainty."""
    max_correction_deg: float = 3.0
    max_rejections: int = 5
    reloc_radius: float = 3.0
    reloc_step: float = 1.0
    reloc_yaw_deg: float = 45.0
    reloc_yaw_step_deg: float = 15.0
    reloc_refine: int = 6
    """candidates of the grid (best coarse fitness first) refined by a full registration."""
    reloc_min_fitness: float = 0.6
    reloc_every: int = 5
    """while LOST, scans between two relocalization attempts (each costs ~10 registrations)."""


class Status(enum.StrEnum):
    OK = "OK"
    DEGENERATE = "DEGENERATE"
    LOST = "LOST"


@dataclass(frozen=True)
class Health:
    fitness: float
    """fraction of the scan points within `inlier_distance` of the prescan."""
    rmse: float
    """m: point-to-plane RMSE of the inliers."""
    degeneracy: float
    """smallest eigenvalue of sum(n n^T) / inliers on planar prescan points (0: unconstrained
    along `direction`, 1/3: equally constrained in every direction)."""
    direction: np.ndarray
    """(3,) map-frame direction of that eigenvalue: the least constrained direction."""
    inliers: int
    information: np.ndarray = field(default_factory=lambda: np.zeros((3, 3)))
    """(3, 3) sum of n n^T over the planar inliers: the translation block of the
    point-to-plane Hessian (per unit residual variance)."""


@dataclass(frozen=True)
class Estimate:
    pose: np.ndarray
    """(4, 4) base pose in the map frame (map <- base)."""
    status: Status
    health: Health
    accepted: bool
    """False when the scan was rejected and the pose comes from odometry alone."""
    relocalized: bool = False
    ms: float = 0.0
    position_std: float = 0.0
    """m: the localizer's position uncertainty along its worst direction after this scan
    (grows while scans are rejected or degenerate: the signal for 'localization degraded')."""

    @property
    def direction(self) -> np.ndarray | None:
        return self.health.direction if self.status is Status.DEGENERATE else None


@dataclass
class PrescanMap:
    """The prescan, thinned, with normals, a k-d tree for health and KISS-ICP's voxel map."""

    points: np.ndarray
    normals: np.ndarray
    tree: cKDTree
    voxels: VoxelHashMap = field(repr=False)

    @classmethod
    def from_points(cls, points: np.ndarray, config: LocalizerConfig | None = None
                    ) -> "PrescanMap":
        cfg = config or LocalizerConfig()
        # One point per voxel, the centroid, with the normal of the voxel's points
        centroids, normals, _ = voxel_stats(np.asarray(points, np.float64), cfg.map_sample)
        # Where the prescan is sparse (far, high), normals from voxels three times larger
        sparse = np.isnan(normals[:, 0])
        if sparse.any():
            _, coarse, cell = voxel_stats(centroids, 3 * cfg.map_sample)
            normals[sparse] = np.nan_to_num(coarse[cell[sparse]])
        tree = cKDTree(centroids)
        voxels = VoxelHashMap(cfg.map_voxel_size, 1e9, cfg.max_points_per_voxel)
        # Once, never update() (it trims far points); shuffled, as full voxels keep the first
        voxels.add_points(centroids[np.random.default_rng(0).permutation(len(centroids))])
        return cls(points=centroids, normals=normals, tree=tree, voxels=voxels)


def voxel_keys(points: np.ndarray, size: float) -> np.ndarray:
    """One int64 per voxel of `size` (coordinates within +-1,000,000 voxels of the origin)."""
    k = np.floor(points / size).astype(np.int64) + (1 << 20)
    return (k[:, 0] << 42) | (k[:, 1] << 21) | k[:, 2]


def voxel_stats(points: np.ndarray, voxel: float, min_points: int = 4
                ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Per occupied voxel: the centroid and the smallest principal axis (unit normal); and
    each point's voxel index.

    One covariance per voxel from a few bincounts (linear time). The normal is NaN where a
    voxel holds fewer than `min_points` points, and the zero vector where they are not
    planar (corners, edges, both faces of a thin wall), so that such points constrain nothing.
    """
    _, cell, counts = np.unique(voxel_keys(points, voxel), return_inverse=True,
                                return_counts=True)
    cell = cell.ravel()
    n = counts.astype(float)
    mean = np.stack([np.bincount(cell, points[:, a]) / n for a in range(3)], axis=1)
    cov = np.empty((len(counts), 3, 3))
    for a in range(3):
        for b in range(a, 3):
            cov[:, a, b] = cov[:, b, a] = (np.bincount(cell, points[:, a] * points[:, b]) / n
                                           - mean[:, a] * mean[:, b])
    values, vectors = np.linalg.eigh(cov)
    normals = vectors[:, :, 0]
    normals[values[:, 0] > 0.1 * values[:, 1]] = 0.0
    normals[counts < min_points] = np.nan
    return mean, normals, cell


def assess(prescan: PrescanMap, points_map: np.ndarray, inlier_distance: float) -> Health:
    """Health of scan points already placed in the map frame."""
    dist, idx = prescan.tree.query(points_map, distance_upper_bound=inlier_distance)
    inlier = np.isfinite(dist)
    count = int(inlier.sum())
    normals = prescan.normals[idx[inlier]]
    planar = np.einsum("ni,ni->n", normals, normals) > 0.5  # corners and edges have none
    if planar.sum() < 3:
        return Health(count / max(len(points_map), 1), float("inf"), 0.0,
                      np.array([1.0, 0.0, 0.0]), count)
    normals = normals[planar]
    offsets = points_map[inlier][planar] - prescan.points[idx[inlier][planar]]
    residuals = np.einsum("ni,ni->n", offsets, normals)
    information = normals.T @ normals
    values, vectors = np.linalg.eigh(information / len(normals))
    direction = vectors[:, 0] * np.sign(vectors[np.argmax(np.abs(vectors[:, 0])), 0])
    return Health(fitness=count / len(points_map), rmse=float(np.sqrt(np.mean(residuals ** 2))),
                  degeneracy=float(values[0]), direction=direction, inliers=count,
                  information=information)


def refine(prescan: PrescanMap, source: np.ndarray, pose: np.ndarray, distance: float,
           iterations: int, kernel: float) -> tuple[np.ndarray, np.ndarray]:
    """Point-to-plane Gauss-Newton steps on the prescan normals (source in the base frame).

    KISS-ICP matches points to points, which on a sampled map leaves centimetres of grain;
    a couple of point-to-plane steps from its result remove it. Returns the pose and the
    translation information sum(n n^T) of the last step's correspondences.
    """
    pose, information = pose.copy(), np.zeros((3, 3))
    for _ in range(iterations):
        points = transform(source, pose)
        dist, idx = prescan.tree.query(points, distance_upper_bound=distance)
        inlier = np.isfinite(dist)
        if inlier.sum() < 6:
            break
        p, n = points[inlier], prescan.normals[idx[inlier]]
        r = np.einsum("ni,ni->n", p - prescan.points[idx[inlier]], n)
        # Jacobian of each residual in (translation, rotation) of a map-frame perturbation
        jac = np.hstack([n, np.cross(p, n)])
        w = 1.0 / (1.0 + (r / kernel) ** 2) ** 2  # Geman-McClure, as KISS-ICP
        hessian = jac.T @ (jac * w[:, None]) + 1e-6 * np.eye(6)
        step = -np.linalg.solve(hessian, jac.T @ (w * r))
        rot = Rotation.from_rotvec(step[3:]).as_matrix()
        pose = se3(rot @ pose[:3, :3], rot @ pose[:3, 3] + step[:3])
        information = n.T @ n
    return pose, information


def subsample(points: np.ndarray, count: int, rng: np.random.Generator) -> np.ndarray:
    """At most `count` points picked at random: the sensor's own density, for health."""
    if len(points) <= count:
        return points
    return points[np.sort(rng.choice(len(points), count, replace=False))]


def thin(points: np.ndarray, voxel: float, max_points: int) -> np.ndarray:
    """One point per voxel, then every k-th so that at most `max_points` remain."""
    sampled = voxel_down_sample(points, voxel)
    return sampled[:: max(1, int(np.ceil(len(sampled) / max_points)))]


def transform(points: np.ndarray, pose: np.ndarray) -> np.ndarray:
    return points @ pose[:3, :3].T + pose[:3, 3]


def pose_from_xyz_rpy(x: float, y: float, z: float, roll: float = 0.0, pitch: float = 0.0,
                      yaw: float = 0.0) -> np.ndarray:
    rot = Rotation.from_euler("xyz", [roll, pitch, yaw]).as_matrix()
    return se3(rot, np.array([x, y, z], dtype=float))


def yaw_of(pose: np.ndarray) -> float:
    return float(np.arctan2(pose[1, 0], pose[0, 0]))


class Localizer:
    """Tracks the base pose in the prescan map, one LiDAR sweep at a time."""

    def __init__(self, prescan: PrescanMap, initial_pose: np.ndarray,
                 sensor_pose: np.ndarray | None = None, config: LocalizerConfig | None = None):
        self.config = cfg = config or LocalizerConfig()
        self.prescan = prescan
        self.pose = np.asarray(initial_pose, dtype=float).copy()
        self.sensor_pose = np.eye(4) if sensor_pose is None else np.asarray(sensor_pose, float)
        self.preprocessor = Preprocessor(cfg.max_range, cfg.min_range, True, cfg.threads)
        self.registration = Registration(cfg.max_iterations, cfg.convergence, cfg.threads)
        self.thorough = Registration(50, 1e-4, cfg.threads)  # relocalization: far from the guess
        self.rejections = 0
        self.scans_since_degenerate = cfg.degenerate_hold_scans + 1
        self.recent_degeneracy: deque[float] = deque(maxlen=cfg.degeneracy_window)
        self.status = Status.OK
        self.recent_fitness: float | None = None  # running average over accepted scans
        self.lost_scans = 0
        self.covariance = np.eye(3) * cfg.fix_std ** 2  # of the position, map frame
        self.rng = np.random.default_rng(0)

    def update(self, points: np.ndarray, timestamps: np.ndarray,
               increment: OdometryIncrement) -> Estimate:
        """Register one sweep (sensor frame, per-point times) given the odometry since the last."""
        cfg, start = self.config, time.perf_counter()
        # Predict: the last estimate moved by odometry, and its position uncertainty grown
        prior = self.pose @ increment.delta
        rot = self.pose[:3, :3]
        self.covariance = self.covariance + rot @ increment.covariance[:3, :3] @ rot.T
        predicted = self.covariance
        # Deskew the sweep with the odometry motion, expressed in the sensor frame
        motion = np.linalg.inv(self.sensor_pose) @ increment.delta @ self.sensor_pose
        frame = self.preprocessor.preprocess(points, timestamps, motion)
        # Voxelize, and move the points into the base frame
        source = transform(thin(frame, cfg.scan_voxel_size, cfg.max_points), self.sensor_pose)
        sample = transform(subsample(frame, cfg.health_points, self.rng), self.sensor_pose)
        if self.status is Status.LOST:
            self.lost_scans += 1
            if (self.lost_scans - 1) % cfg.reloc_every == 0:
                return self._relocalize(source, sample, prior, start)
            self.pose = prior
            return Estimate(prior.copy(), Status.LOST, assess(self.prescan, transform(
                sample, prior), cfg.inlier_distance), accepted=False,
                ms=(time.perf_counter() - start) * 1e3, position_std=self._std())
        # Register against the prescan from the prior: KISS-ICP, then point-to-plane steps
        pose = self._align(source, prior, cfg.max_correspondence, cfg.kernel)
        pose, information = refine(self.prescan, source, pose, cfg.refine_distance,
                                   cfg.refine_iterations, cfg.refine_kernel)
        # Health of the registered scan, on raw points
        health = assess(self.prescan, transform(sample, pose), cfg.inlier_distance)
        # Degenerate: along the weak direction, odometry weighed against the scan's information
        degenerate = health.degeneracy < cfg.degeneracy_threshold
        self.recent_degeneracy.append(health.degeneracy)
        weak = float(np.median(self.recent_degeneracy)) < cfg.degeneracy_threshold
        self.scans_since_degenerate = 0 if weak else self.scans_since_degenerate + 1
        status = Status.DEGENERATE if self.scans_since_degenerate <= cfg.degenerate_hold_scans \
            else Status.OK
        covariance = np.eye(3) * cfg.fix_std ** 2
        if degenerate:
            pose, covariance = self._blend_weak(prior, pose, health, information)
        # Gate: reject poor fits and implausible corrections
        accepted = self._fits(health.fitness) and self._plausible(prior, pose, predicted)
        # Update step: the new estimate, rejections counted towards LOST
        self.rejections = 0 if accepted else self.rejections + 1
        if accepted:
            self._remember(health.fitness)
            self.covariance = covariance
        if self.rejections >= cfg.max_rejections:
            status, self.lost_scans = Status.LOST, 0
        self.pose, self.status = (pose if accepted else prior), status
        return Estimate(self.pose.copy(), status, health, accepted,
                        ms=(time.perf_counter() - start) * 1e3, position_std=self._std())

    def _align(self, source: np.ndarray, guess: np.ndarray, max_corr: float, kernel: float,
               registration: Registration | None = None) -> np.ndarray:
        return (registration or self.registration).align_points_to_map(
            source, self.prescan.voxels, guess, max_corr, kernel)

    def _blend_weak(self, prior: np.ndarray, pose: np.ndarray, health: Health,
                    information: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Scalar Kalman update along the weak direction; the scan alone elsewhere.

        `information`: sum(n n^T) of the registration's own correspondences, which is what
        the scan's estimate along the weak direction rests on.
        """
        cfg, weak = self.config, health.direction
        variance = float(weak @ self.covariance @ weak)
        # The scan's information along it, above the noise floor and deflated for correlation
        excess = float(weak @ information @ weak) - cfg.information_floor * np.trace(information)
        info = cfg.independent_fraction * max(excess, 0.0)
        gain = variance * info / (variance * info + max(health.rmse, 0.02) ** 2)
        correction = pose[:3, 3] - prior[:3, 3]
        along = weak @ correction
        blended = pose.copy()
        blended[:3, 3] = prior[:3, 3] + correction - (1.0 - gain) * along * weak
        outer = np.outer(weak, weak)
        covariance = (np.eye(3) - outer) * cfg.fix_std ** 2 + outer * (1.0 - gain) * variance
        return blended, covariance

    def _fits(self, fitness: float) -> bool:
        recent = self.recent_fitness
        return fitness >= self.config.min_fitness and (
            recent is None or fitness >= self.config.fitness_drop * recent)

    def _remember(self, fitness: float, reset: bool = False) -> None:
        recent = self.recent_fitness
        self.recent_fitness = fitness if reset or recent is None else 0.9 * recent + 0.1 * fitness

    def _plausible(self, prior: np.ndarray, pose: np.ndarray, covariance: np.ndarray) -> bool:
        cfg = self.config
        correction = np.linalg.inv(prior) @ pose
        angle = np.degrees(np.linalg.norm(Rotation.from_matrix(correction[:3, :3]).as_rotvec()))
        sigma = float(np.sqrt(np.linalg.eigvalsh(covariance)[-1]))
        gate = min(cfg.max_correction_m, cfg.correction_floor_m + cfg.correction_sigmas * sigma)
        return np.linalg.norm(correction[:3, 3]) <= gate and angle <= cfg.max_correction_deg

    def _relocalize(self, source: np.ndarray, sample: np.ndarray, guess: np.ndarray,
                    start: float) -> Estimate:
        """LOST: score a grid of poses around the dead-reckoned one, refine the best few.

        A fit is taken; among near-equal fits, the one nearest the guess. Where the geometry is
        degenerate (along a corridor every shift fits alike) the fit fixes every direction but
        the weak one, which keeps the dead-reckoned position, and the status is DEGENERATE:
        waiting in a corridor for a fit that pins its axis would wait for ever.
        """
        cfg = self.config
        candidates = grid_candidates(guess, cfg.reloc_radius, cfg.reloc_step,
                                     cfg.reloc_yaw_deg, cfg.reloc_yaw_step_deg)
        probe = source[:: max(1, len(source) // 300)]
        coarse = [assess(self.prescan, transform(probe, c), 2 * cfg.inlier_distance).fitness
                  for c in candidates]
        results = []
        best_coarse = [int(i) for i in np.argsort(coarse)[::-1][: cfg.reloc_refine]]
        for initial in [guess, *(candidates[i] for i in best_coarse)]:  # dead reckoning first
            pose = initial
            for scale in (4.0, 2.0, 1.0):  # coarse to fine, as register_once
                pose = self._align(source, pose, scale * cfg.max_correspondence,
                                   scale * cfg.kernel, self.thorough)
            pose, _ = refine(self.prescan, source, pose, cfg.refine_distance,
                             cfg.refine_iterations + 1, cfg.refine_kernel)
            results.append((pose, assess(self.prescan, transform(sample, pose),
                                         cfg.inlier_distance)))
        top = max(h.fitness for _, h in results)
        best, best_health = min(
            ((p, h) for p, h in results if h.fitness >= top - 0.005),
            key=lambda r: np.linalg.norm(r[0][:3, 3] - guess[:3, 3]))
        found = best_health.fitness >= cfg.reloc_min_fitness
        degenerate = best_health.degeneracy < cfg.degeneracy_threshold
        status = Status.LOST if not found else Status.DEGENERATE if degenerate else Status.OK
        if found:
            self.rejections = 0
            self._remember(best_health.fitness, reset=True)
            weak = best_health.direction
            dead_reckoned = float(weak @ self.covariance @ weak)  # grown while LOST
            self.covariance = np.eye(3) * cfg.fix_std ** 2
            if degenerate:  # along the weak direction: where odometry says, as uncertain
                best = best.copy()
                best[:3, 3] += weak * (weak @ (guess[:3, 3] - best[:3, 3]))
                self.covariance += np.outer(weak, weak) * dead_reckoned
                self.scans_since_degenerate = 0
        self.pose, self.status = (best if found else guess), status
        return Estimate(self.pose.copy(), status, best_health, accepted=found, relocalized=found,
                        ms=(time.perf_counter() - start) * 1e3, position_std=self._std())

    def _std(self) -> float:
        return float(np.sqrt(np.linalg.eigvalsh(self.covariance)[-1]))


def grid_candidates(center: np.ndarray, radius: float, step: float, yaw_deg: float,
                    yaw_step_deg: float) -> list[np.ndarray]:
    """Poses on an x-y-yaw grid around `center` (map frame), the centre included."""
    offsets = np.arange(-radius, radius + 1e-9, step)
    yaws = np.radians(np.arange(-yaw_deg, yaw_deg + 1e-9, yaw_step_deg))
    out = []
    for dyaw in yaws:
        rot = Rotation.from_euler("z", dyaw).as_matrix() @ center[:3, :3]
        for dx in offsets:
            for dy in offsets:
                out.append(se3(rot, center[:3, 3] + np.array([dx, dy, 0.0])))
    return out


def register_once(prescan: PrescanMap, points: np.ndarray, initial: np.ndarray,
                  config: LocalizerConfig | None = None) -> tuple[np.ndarray, Health, Status]:
    """One scan against a map, coarse to fine, from an initial guess (map <- scan)."""
    cfg = config or LocalizerConfig()
    registration = Registration(100, 1e-4, cfg.threads)
    source = thin(np.asarray(points, dtype=np.float64), cfg.scan_voxel_size, 4 * cfg.max_points)
    pose = np.asarray(initial, dtype=float)
    for scale in (4.0, 2.0, 1.0):
        pose = registration.align_points_to_map(source, prescan.voxels, pose,
                                                scale * cfg.max_correspondence,
                                                scale * cfg.kernel)
    pose, _ = refine(prescan, source, pose, cfg.refine_distance, 3, cfg.refine_kernel)
    sample = subsample(np.asarray(points, dtype=np.float64), cfg.health_points,
                       np.random.default_rng(0))
    health = assess(prescan, transform(sample, pose), cfg.inlier_distance)
    if health.fitness < cfg.min_fitness:
        status = Status.LOST
    elif health.degeneracy < cfg.degeneracy_threshold:
        status = Status.DEGENERATE
    else:
        status = Status.OK
    return pose, health, status
