"""``pid_observer_adaptive``: the observer-PID that identifies its delay (and its sensor noise) online.

``pid_observer`` (``repro.control.observer``) is built for one delay and breaks two control periods
away from it (issue 26's table: built for 0.1 s, it loses every leader at 0.3 s). This controller is
built from the nominal config plus the *ranges* it may meet (``bank:`` in
``configs/pid/observer_adaptive.yaml``, the training ranges of ``configs/env_randomized.yaml``) and is
never told the run's condition.

Design: **multiple-model adaptive estimation** (MMAE; Magill 1965, Bar-Shalom et al. 2001 ch. 11). One
Kalman filter per hypothesis ``(delay d, sensor sigma s)`` -- the delay is a whole number of 0.1 s
periods here, so ``d`` in 0..5 covers 0-0.5 s exactly -- each fed the slot measurement as that
hypothesis would place it, ``z_d = O_{k-d} (+) e_k`` (the odometry pose when the measurement was taken
under ``d``). A wrong ``d`` attributes the follower's own accelerations to the slot, which a
constant-velocity model cannot explain, so its innovations grow; each hypothesis' log-weight
accumulates its evidence each period -- its innovation log-likelihood, or (the shipped tuning) minus its
prediction miss, below -- with forgetting ``forgetting`` per period, so a weight never locks in. The command is the
observer-PID's with the most probable hypothesis' filter and delay: feedforward of its slot velocity + PID on its
delay-compensated error. Two classical refinements (0.10.0, tuned with the forgetting by ``repro tune
observer-adaptive``): a gain schedule on the noise hypothesis (``noise_gain_scale``: the PID's kp and ki shrink
geometrically to that factor under the noisiest sigma, where a stiff loop amplifies the noisy estimate) and a switch
margin (hysteresis, in the evidence's units).
What scores the hypotheses (``bank.evidence``, 0.13.0): a leader's manoeuvre makes every filter's innovations large for
a period or two, and the largest sigma explains them best, so under the likelihoods the bank acted on its slowest
filter with its softest gains exactly while the slot sped up. Scored instead by how well each filter *predicted* the
measurement ``evidence_horizon`` periods ahead (``evidence: prediction``, the squared miss in units of the nominal
sigma), the fast filter wins a manoeuvre and a smooth one a noisy sensor; the tuning chose it over the likelihoods.
The start-up hold (0.15.0, ``bank.noise_hold_periods``, chosen by the tuning's second stage): for the first scored
periods of an episode the bank acts on the nominal sigma hypothesis, the delay still chosen by the evidence. The
start-up correction (the follower's first second, from its initial offset) makes every filter's prediction misses
large, and the smoothest filter explained them best: one period acting on it -- its velocity estimate lags the
correction -- cost the next half-second (docs/diagnosis.md). The hold ends early once the bank has acted on a delay
longer than the nominal one: held through a long delay's identification, the base lost leaders at 0.4-0.5 s on fresh
motions, where the smoother filters had held them.
An option measured and not used (0.12.0, ``bank.noise_window``): the sigma hypothesis chosen by a robust noise
estimate (``SecondDifferenceNoise``) that a leader's manoeuvre does not move; it wins the one-axis conditions and
loses the combinations of the training ranges, where the likelihoods' choice also absorbs the estimate's other errors.
Under a residual (``repro.learn.residual``) the composer calls ``sent`` with the total command, so the dead
reckoning follows what the robot was really told to do.

Why MMAE and not a cross-correlation of commands with their echo: the correlation needs the
follower to excite its own motion (it is quiet exactly when it holds the slot), and it gives a
delay only, not the filter that goes with it; the bank scores every hypothesis at every step with
the very filter it then uses, handles a lost packet (every filter only predicts) and a noisier
sensor (the sigma hypotheses) in the same way, and is a few batched 6x6 operations per period.
"""

from __future__ import annotations

import math
from collections import deque

import numpy as np

from repro.config import EnvConfig
from repro.control.observer import DriveOdometry, ObserverParams, SlotTracking, body_frame_error
from repro.control.pid import PIDController, PIDGains
from repro.envs import task as T


def extrapolate(x: np.ndarray, t: float, turn: bool) -> np.ndarray:
    """States (..., 6) = (x, y, psi, vx, vy, w) ``t`` seconds ahead, at constant velocity or, with ``turn``, in a
    coordinated turn (Bar-Shalom et al. 2001, sec. 11.7): the velocity vector rotates at the yaw rate w, so a slot
    that a leader carries round at a constant body twist -- a point fixed in the leader's frame moves on a circle --
    is predicted on its circle, not on the tangent. A new array; for |w t| < 1e-9 both are the same straight line."""
    out = np.array(x, dtype=float, copy=True)
    if not turn:
        out[..., :3] += t * out[..., 3:]
        return out
    vx, vy, w = x[..., 3], x[..., 4], x[..., 5]
    a = w * t
    small = np.abs(a) < 1e-9
    w_safe = np.where(small, 1.0, w)
    sin_a, cos_a = np.sin(a), np.cos(a)
    s_over_w = np.where(small, t, sin_a / w_safe)  # the integral of cos(w tau) over [0, t]
    c_over_w = np.where(small, 0.0, (1.0 - cos_a) / w_safe)  # the integral of sin(w tau)
    out[..., 0] += s_over_w * vx - c_over_w * vy
    out[..., 1] += c_over_w * vx + s_over_w * vy
    out[..., 2] += a
    out[..., 3] = cos_a * vx - sin_a * vy
    out[..., 4] = sin_a * vx + cos_a * vy
    return out


class KalmanBank:
    """Constant-velocity Kalman filters on (x, y, psi, vx, vy, w), one per (delay, sigma) hypothesis, stepped
    together (numpy, batched). A filter's covariance does not depend on its measurements, only on its sigma and
    on which packets arrived -- the same for every delay -- so the bank keeps one covariance per sigma. The model
    (F, Q, R and the initial covariance) is block-diagonal per axis, so each covariance is three 2x2 blocks
    (position, velocity) and the innovation covariance is diagonal: the bank steps the blocks' four entries as
    arrays (S, 3), the same arithmetic as the 6x6 matrix form without its zero products.

    ``turn`` (``bank.motion_model: coordinated_turn``, issue 39): the states are predicted in a coordinated turn
    (:func:`extrapolate`) instead of on a straight line; the covariances stay the constant-velocity model's (the
    turn's Jacobian couples x and y through w t, at most 0.15 rad a period here, and the bank's one covariance per
    sigma depends on no state)."""

    def __init__(
        self, dt: float, params: ObserverParams, n_delays: int, sigmas: np.ndarray, horizon: int = 0, turn: bool = False
    ):
        self.dt = dt
        self.turn = bool(turn)
        # > 0: each step also measures how well every filter predicted this measurement ``horizon`` periods ago
        # (``prediction_sq``); it keeps that many posteriors
        self.horizon = int(horizon)
        psd = np.array([params.accel_psd, params.accel_psd, params.yaw_accel_psd])
        self.q00, self.q01, self.q11 = psd * dt**3 / 3, psd * dt**2 / 2, psd * dt  # (3,) per axis
        self.r = np.maximum(np.asarray(sigmas, float), 1e-4)[:, None] ** 2  # (S, 1)
        self.n_delays, self.n_sigmas = int(n_delays), len(sigmas)
        self.reset()

    def reset(self) -> None:
        self.x = np.zeros((self.n_delays, self.n_sigmas, 6))
        shape = (self.n_sigmas, 3)
        self.p00, self.p01, self.p10, self.p11 = np.ones(shape), np.zeros(shape), np.zeros(shape), np.full(shape, 4.0)
        self.initialised = False
        self.past: deque[np.ndarray] = deque(maxlen=max(self.horizon, 1))  # posteriors, newest last
        self.prediction_sq = np.zeros((self.n_delays, self.n_sigmas))

    def step(self, z: np.ndarray | None) -> np.ndarray:
        """Predict one period, then update each filter with its delay's measurement ``z[d]`` (D, 3); ``None``: a
        lost packet (predict only). Returns the innovation log-likelihoods (D, S) (zeros if none). With ``horizon``,
        ``prediction_sq`` (D, S) is then each filter's squared error (m^2 + rad^2) in predicting ``z`` from its
        posterior ``horizon`` periods ago (fewer at an episode's start), constant velocity."""
        if not self.initialised:
            if z is not None:
                self.x[:, :, :3] = z[:, None, :]
                self.initialised = True
                if self.horizon:
                    self.past.append(self.x.copy())
            return np.zeros((self.n_delays, self.n_sigmas))
        dt = self.dt
        self.x = x = extrapolate(self.x, dt, self.turn)
        a00, a01 = self.p00 + self.p10 * dt, self.p01 + self.p11 * dt  # F P
        self.p00 = a00 + a01 * dt + self.q00  # F P F' + Q
        self.p01 = a01 + self.q01
        self.p10 = self.p10 + self.p11 * dt + self.q01
        self.p11 = self.p11 + self.q11
        if z is None:
            if self.horizon:
                self.past.append(x.copy())
            return np.zeros((self.n_delays, self.n_sigmas))
        if self.horizon:
            h = min(self.horizon, len(self.past))
            then = self.past[-h]
            miss = z[:, None, :] - extrapolate(then, h * dt, self.turn)[..., :3]
            miss[..., 2] = (miss[..., 2] + math.pi) % (2 * math.pi) - math.pi
            self.prediction_sq = (miss * miss).sum(-1)
        innov = z[:, None, :] - x[..., :3]  # (D, S, 3)
        innov[..., 2] = (innov[..., 2] + math.pi) % (2 * math.pi) - math.pi
        s = self.p00 + self.r  # (S, 3): the diagonal of the innovation covariance
        s_inv = 1.0 / s
        k0, k1 = self.p00 * s_inv, self.p10 * s_inv  # the gains of position and velocity
        x[..., :3] += k0 * innov
        x[..., 3:] += k1 * innov
        self.p00, self.p01, self.p10, self.p11 = (
            self.p00 - k0 * self.p00,
            self.p01 - k0 * self.p01,
            self.p10 - k1 * self.p00,
            self.p11 - k1 * self.p01,
        )
        if self.horizon:
            self.past.append(x.copy())
        maha = (innov * innov * s_inv).sum(-1)
        log_det = np.log(s[:, 0] * s[:, 1] * s[:, 2])
        return -0.5 * (maha + log_det[None, :] + 3 * math.log(2 * math.pi))


class SecondDifferenceNoise:
    """A robust estimate of the sensor sigma: the median absolute second difference of the measured slot position.

    White noise of sigma s gives second differences z_k - 2 z_(k-1) + z_(k-2) of standard deviation sqrt(6) s; a
    leader manoeuvre (a step in the slot's velocity) gives one or two large ones, which the median ignores. The bank's
    likelihoods cannot tell the two apart -- a manoeuvre's innovations are large for a period or two, and a large
    sigma explains them best -- so under the likelihoods a manoeuvre switches the bank to its noisiest, slowest filter
    and its softest gains exactly when the slot speeds up (docs/diagnosis.md, 0.12.0). Across lost packets the
    difference is the divided one over the real spacing, scaled to the same unit (a straight line still gives 0; only
    consecutive measurements was measured too, and waited too long for its samples at high loss). One estimate per
    delay hypothesis (the measured position depends on where the follower was when it was taken)."""

    def __init__(self, window: int):
        self.window = int(window)
        self.reset()

    def reset(self) -> None:
        self.last: deque[tuple[int, np.ndarray]] = deque(maxlen=3)
        self.diffs: np.ndarray | None = None  # (window, D, 2), a ring: the last ``window`` differences
        self.count = 0  # differences seen (the ring holds the last min(count, window))
        self.period = 0

    def add(self, z: np.ndarray | None) -> None:
        """``z``: this period's measured slot pose per delay (D, 3), None for a lost packet. Called every period."""
        self.period += 1
        if z is None:
            return
        self.last.append((self.period, z[:, :2].copy()))
        if len(self.last) == 3:
            (t0, z0), (t1, z1), (t2, z2) = self.last
            h1, h2 = t1 - t0, t2 - t1
            d = (z2 - z1) / h2 - (z1 - z0) / h1
            # its standard deviation under white noise of sigma s, in units of s (sqrt(6) at unit spacing)
            scale = math.sqrt(1 / h2**2 + (1 / h1 + 1 / h2) ** 2 + 1 / h1**2)
            if self.diffs is None:
                self.diffs = np.empty((self.window, *d.shape))
            self.diffs[self.count % self.window] = (
                np.abs(d) / scale
            )  # (D, 2), each a draw of |N(0, s^2)| under white noise
            self.count += 1

    def __len__(self) -> int:
        return min(self.count, self.window)

    def sigma(self, delay_index: int) -> float:
        # the median (np.median's value to the bit: the middle one, or the mean of the two) by a partial sort, a tenth
        # of np.median's cost at these sizes; it runs every period of every pair
        if self.diffs is None:
            raise RuntimeError("sigma() before any difference was added")
        v = self.diffs[: len(self), delay_index].ravel()
        h = v.size // 2
        if v.size % 2:
            return float(np.partition(v, h)[h]) / 0.6745  # MAD = 0.6745 s
        p = np.partition(v, (h - 1, h))
        return float((p[h - 1] + p[h]) / 2) / 0.6745


class RawPIDBlend:
    """The blend of 0.18.0 (``bank.blend``, ``repro.config.RawPIDBlendConfig``): where the sensor is noisy or packets
    are lost,
    the command moves toward a plain PID on the raw measured error (``pid_tuned``'s gains).

    Why: with a 5 cm sensor or half the packets lost, ``pid_tuned`` -- no filter, no feedforward, no delay
    compensation -- beat this observer-PID by about a fifth, and a base told its delay and its sigma still did not
    close the gap at 5 cm (docs/diagnosis.md, 0.17.0); its gains and filter densities were at their optimum (measured
    by hand: stiffer or softer gains, faster or slower filters under the noisiest hypothesis were all worse). Neither
    loop is better everywhere, so the blend is scheduled on what the robot can measure: a robust sigma estimate
    (:class:`SecondDifferenceNoise`, which a leader's manoeuvre does not move) and the share of lost packets. The
    observer's weight is the product of a ramp on each; where neither is high it is 1, the observer-PID alone.

    The start-up hold (0.24.0, ``hold_slot_until_packets``): until that many packets have arrived, a lost packet's raw
    PID reads the last measured slot seen from the odometry pose now (``observer.body_frame_error``), not the last
    error repeated. Repeating the error extrapolates the relative motion it saw, which usually pays; before a second
    packet it has seen none, and through an outage right after the first packet it drives the follower on past a slot
    it has already reached (docs/diagnosis.md, "The start-up outage at burst_len 3")."""

    def __init__(
        self,
        pid: PIDController,
        window: int,
        min_noise_samples: int,
        min_loss_samples: int,
        noise_low: float,
        noise_high: float,
        weight_at_noise_high: float,
        loss_low: float,
        loss_high: float,
        weight_at_loss_high: float,
        outage_low: int = 0,
        outage_high: int = 0,
        weight_at_outage_high: float = 1.0,
        hold_slot_until_packets: int = 0,
    ):
        self.pid = pid
        self.hold_slot_until_packets = int(hold_slot_until_packets)
        self.outage_low, self.outage_high, self.w_outage = (
            int(outage_low),
            int(outage_high),
            float(weight_at_outage_high),
        )
        self.noise = SecondDifferenceNoise(window)
        self.window = int(window)
        self.min_noise_samples, self.min_loss_samples = int(min_noise_samples), int(min_loss_samples)
        self.noise_low, self.noise_high, self.w_noise = float(noise_low), float(noise_high), float(weight_at_noise_high)
        self.loss_low, self.loss_high, self.w_loss = float(loss_low), float(loss_high), float(weight_at_loss_high)
        self.reset()

    def reset(self) -> None:
        self.pid.reset()
        self.noise.reset()
        self.arrived: deque[bool] = deque(maxlen=self.window)
        self.weight = 1.0  # the observer's share of the last command
        self.outage = 0  # packets lost in a row
        self.sigma_estimate_m = 0.0
        self.loss_estimate = 0.0
        self.packets = 0  # packets arrived this episode
        self.last_slot: np.ndarray | None = None  # the last measured slot (odometry frame, the acted-on delay's)

    def mix(
        self,
        u_observer: np.ndarray,
        error: np.ndarray,
        z: np.ndarray,
        fresh: bool,
        delay_index: int,
        now: np.ndarray | None = None,
    ) -> np.ndarray:
        """This period's command: ``u_observer`` (the observer-PID's) blended with the raw PID's on ``error`` (the
        measured error, repeated on a lost packet, as a plain PID sees it). ``z``: the measured slot pose per delay
        hypothesis (D, 3); ``delay_index``: the acted-on one, whose measurements the sigma estimate reads; ``now``:
        the odometry pose this period (before this command), which the start-up hold reads."""
        self.packets += int(bool(fresh))
        if self.packets < self.hold_slot_until_packets:  # the start-up hold (0.24.0); off: never
            if fresh:
                self.last_slot = np.array(z[delay_index], float)
            elif self.last_slot is not None and now is not None:
                error = body_frame_error(self.last_slot, now)  # no velocity seen yet, so hold the slot
        u_raw = self.pid.velocity(np.asarray(error, float))  # every period, so its integral is always current
        self.noise.add(z if fresh else None)
        self.arrived.append(bool(fresh))
        w = 1.0
        if len(self.noise) >= self.min_noise_samples:
            self.sigma_estimate_m = max(self.noise.sigma(delay_index), 1e-6)
            x = (math.log(self.sigma_estimate_m) - math.log(self.noise_low)) / (
                math.log(self.noise_high) - math.log(self.noise_low)
            )
            w *= 1.0 - (1.0 - self.w_noise) * min(max(x, 0.0), 1.0)
        if len(self.arrived) >= self.min_loss_samples:
            self.loss_estimate = 1.0 - sum(self.arrived) / len(self.arrived)
            x = (self.loss_estimate - self.loss_low) / (self.loss_high - self.loss_low)
            w *= 1.0 - (1.0 - self.w_loss) * min(max(x, 0.0), 1.0)
        self.outage = 0 if fresh else self.outage + 1
        if self.outage_high > 0:
            x = (self.outage - self.outage_low) / (self.outage_high - self.outage_low)
            w *= 1.0 - (1.0 - self.w_outage) * min(max(x, 0.0), 1.0)
        self.weight = w
        return w * u_observer + (1.0 - w) * u_raw


class AdaptiveObserverPIDController(SlotTracking):
    """Observer-PID on the most probable of a bank of (delay, noise) hypotheses (MMAE)."""

    name = "adaptive observer PID"

    def __init__(
        self,
        env_cfg: EnvConfig,
        gains: dict[str, PIDGains],
        params: ObserverParams,
        delays_steps: list[int],
        sigmas: list[float],
        forgetting: float = 0.98,
        noise_gain_scale: float = 1.0,
        switch_margin: float = 0.0,
        prior_nats: float = 0.0,
        noise_window: int = 0,
        noise_min_samples: int = 10,
        evidence: str = "likelihood",
        evidence_horizon: int = 2,
        noise_hold_periods: int = 0,
        blend: RawPIDBlend | None = None,
        motion_model: str = "constant_velocity",
        noise_forgetting: float | None = None,
        delay_gain_scale: float = 1.0,
        delay_dwell_periods: int = 0,
    ):
        self.cfg, self.params = env_cfg, params
        if motion_model not in ("constant_velocity", "coordinated_turn"):
            raise ValueError(f"motion_model must be 'constant_velocity' or 'coordinated_turn', got {motion_model!r}")
        self.turn = motion_model == "coordinated_turn"
        self.blend = blend  # None: the observer-PID alone
        dt = env_cfg.world.control_dt
        self.delays = np.array(delays_steps, dtype=int)  # hypothesis (i, j): delay delays[i], sensor sigma sigmas[j]
        self.sigmas = np.array(sigmas, dtype=float)
        self.hyp_delay = np.repeat(self.delays, len(self.sigmas))  # flattened (i, j), j fastest
        self.hyp_sigma = np.tile(self.sigmas, len(self.delays))
        self.forgetting = float(forgetting)
        # the sigma on slower evidence (None: on the bank's own), and a gain schedule on the acted-on delay (1: off)
        self.noise_forgetting = None if noise_forgetting is None else float(noise_forgetting)
        span = max(int(self.delays.max() - self.delays.min()), 1)
        self.delay_gain = (
            None
            if delay_gain_scale == 1.0
            else float(delay_gain_scale) ** ((self.hyp_delay - self.delays.min()) / span)  # per hypothesis
        )
        self.delay_dwell = int(delay_dwell_periods)  # periods a new delay must be the choice before it is acted on
        self.switch_margin = float(switch_margin)
        self.prior_nats = float(prior_nats)
        self.noise_mad = SecondDifferenceNoise(noise_window) if noise_window > 0 else None
        self.noise_min_samples = int(noise_min_samples)
        self.noise_hold_periods = int(noise_hold_periods)
        if evidence not in ("likelihood", "prediction"):
            raise ValueError(f"evidence must be 'likelihood' or 'prediction', got {evidence!r}")
        self.evidence = evidence
        self.evidence_unit = float(self.sigmas.min()) ** 2  # prediction errors in units of the nominal sigma
        self.pid = PIDController(env_cfg.robot, env_cfg.task, dt, gains)
        # gain schedule on the noise hypothesis: the PID's kp and ki times noise_gain_scale ** (j / (S - 1)) under
        # sigma j (1 at the nominal sigma, noise_gain_scale at the largest): a noisier estimate gets a softer loop
        frac = np.arange(len(self.sigmas)) / max(len(self.sigmas) - 1, 1)
        self.kp_of = self.pid.kp[None, :] * float(noise_gain_scale) ** frac[:, None]  # (S, 3)
        self.ki_of = self.pid.ki[None, :] * float(noise_gain_scale) ** frac[:, None]
        self.bank = KalmanBank(
            dt,
            params,
            len(self.delays),
            self.sigmas,
            horizon=evidence_horizon if evidence == "prediction" else 0,
            turn=self.turn,
        )
        self.odo = DriveOdometry(env_cfg)
        self.lo, self.hi = T.action_limits(env_cfg.robot)
        self.dt = dt
        self.reset()

    @property
    def delay_estimate_s(self) -> float:
        """The delay of the most probable hypothesis (what the controller acts on), seconds."""
        return float(self.hyp_delay[self.best] * self.dt)

    @property
    def noise_estimate_m(self) -> float:
        return float(self.hyp_sigma[self.best])

    def reset(self) -> None:
        self.pid.reset()
        self.bank.reset()
        self.odo.reset()
        self.history: deque[np.ndarray] = deque(
            [self.odo.pose.copy()] * (int(self.hyp_delay.max()) + 1), maxlen=int(self.hyp_delay.max()) + 1
        )
        self.best = int(
            np.argmin(
                np.abs(self.hyp_delay * self.dt - self.cfg.sensing.delay_s)
                + np.abs(self.hyp_sigma - self.cfg.sensing.position_noise_std)
            )
        )  # the nominal hypothesis
        self.nominal = self.best
        # the prior: the nominal figures are what the robot was built for, so their hypothesis starts prior_nats ahead
        # (the lead decays with the forgetting like any evidence); 0 = a flat prior
        self.logw = np.zeros(len(self.hyp_delay))
        self.logw[self.best] = self.prior_nats
        self.logw_noise = np.zeros(len(self.hyp_delay))  # the sigma's slower evidence (noise_forgetting), no prior
        self.scored_periods = 0
        self.pending_delay, self.pending_periods = -1, 0  # delay_dwell: the delay waiting to be acted on, how long
        self.hold_released = False
        self._last_obs = None
        if self.noise_mad is not None:
            self.noise_mad.reset()
        if self.blend is not None:
            self.blend.reset()

    def command(self, error: np.ndarray, fresh: bool = True) -> np.ndarray:
        poses = np.array(self.history)  # oldest first; poses[-1 - d] is the pose d periods ago
        then = poses[len(poses) - 1 - self.delays]  # (D, 3) odometry pose when the measurement was taken, per delay
        c, s = np.cos(then[:, 2]), np.sin(then[:, 2])
        z = np.stack(
            [then[:, 0] + c * error[0] - s * error[1], then[:, 1] + s * error[0] + c * error[1], then[:, 2] + error[2]],
            -1,
        )
        scored = fresh and self.bank.initialised  # the first measurement only initialises the filters
        score = self.bank.step(z if fresh else None).reshape(-1)  # the innovation log-likelihoods
        if self.noise_mad is not None:
            self.noise_mad.add(z if fresh else None)  # every period, so that it knows the spacing of what it saw
        if scored:
            if self.evidence == "prediction":  # the filter that predicts best scores highest (a log-likelihood under
                score = -0.5 * self.bank.prediction_sq.reshape(-1) / self.evidence_unit  # one fixed nominal sigma)
            self.logw = self.forgetting * self.logw + score
            self.logw -= self.logw.max()
            if self.noise_forgetting is not None:
                self.logw_noise = self.noise_forgetting * self.logw_noise + score
                self.logw_noise -= self.logw_noise.max()
            self.scored_periods += 1
            self.best = self._dwell(self._pick()) if self.delay_dwell else self._pick()
        i, d = self.best, int(self.hyp_delay[self.best])
        self.pid.kp, self.pid.ki = self.kp_of[i % len(self.sigmas)], self.ki_of[i % len(self.sigmas)]
        if self.delay_gain is not None:
            self.pid.kp, self.pid.ki = self.pid.kp * self.delay_gain[i], self.pid.ki * self.delay_gain[i]
        x = extrapolate(self.bank.x.reshape(-1, 6)[i], d * self.dt, self.turn)
        if self.blend is None:
            return self.track(x)
        u = self.track(x, send=False)
        u = np.clip(self.blend.mix(u, error, z, fresh, i // len(self.sigmas), self.odo.pose), self.lo, self.hi)
        return self.send(u)

    def _pick(self) -> int:
        """The hypothesis to act on after this period's scoring. Switch only when another hypothesis leads the
        acted-on one by switch_margin nats (hysteresis: each switch moves the estimate, so a near tie must not flip it
        back and forth)."""
        S = len(self.sigmas)
        # the hold ends early, for the episode, once the bank acts on a delay longer than the nominal one: there every
        # filter misses more, and the smoother filters are what hold the leader
        self.hold_released |= bool(self.hyp_delay[self.best] > self.hyp_delay[self.nominal])
        holding = self.scored_periods <= self.noise_hold_periods and not self.hold_released
        # no separate sigma choice: the most probable (delay, sigma); the log-weights' maximum is 0
        if self.noise_mad is None and self.noise_forgetting is None and not holding:
            return int(np.argmax(self.logw)) if -self.logw[self.best] > self.switch_margin else self.best
        # the sigma from the robust estimate (the acted-on one until it has noise_min_samples) or, while holding, the
        # nominal one; the delay from the evidence within that sigma; a new sigma switches at once
        j = self.best % S
        if holding:
            j = self.nominal % S
        elif self.noise_mad is not None and len(self.noise_mad) >= self.noise_min_samples:
            s_hat = max(self.noise_mad.sigma(self.best // S), 1e-5)
            j = int(np.argmin(np.abs(np.log(self.sigmas) - math.log(s_hat))))
        elif self.noise_forgetting is not None:  # the sigma whose evidence, summed over the delays, is largest
            slow = self.logw_noise.reshape(-1, S)
            j = int(np.argmax(np.exp(slow - slow.max()).sum(0)))
        lead = j + S * int(np.argmax(self.logw[j::S]))  # hypotheses are (delay, sigma) flattened, sigma fastest
        if self.best % S != j or self.logw[lead] - self.logw[self.best] > self.switch_margin:
            return lead
        return self.best

    def _dwell(self, choice: int) -> int:
        """``delay_dwell_periods``: act on ``choice`` at once if it keeps the acted-on delay; one with another delay
        only once that delay has been the choice ``delay_dwell_periods`` periods in a row (until then the acted-on
        hypothesis stays). A true change of delay persists; a leader's manoeuvre makes a wrong delay lead for a few
        periods, and then another."""
        d = int(self.hyp_delay[choice])
        if d == int(self.hyp_delay[self.best]):
            self.pending_delay, self.pending_periods = -1, 0
            return choice
        self.pending_periods = self.pending_periods + 1 if d == self.pending_delay else 1
        self.pending_delay = d
        if self.pending_periods >= self.delay_dwell:
            self.pending_delay, self.pending_periods = -1, 0
            return choice
        return self.best

    def telemetry(self) -> dict[str, float]:
        """What a recording draws beside the truth: the acted-on delay and noise hypotheses."""
        out = {"delay_estimate_s": self.delay_estimate_s, "noise_estimate_m": self.noise_estimate_m}
        if self.blend is not None:  # the observer's share of the command, and what schedules it
            out.update(
                {
                    "observer_weight": self.blend.weight,
                    "sigma_estimate_m": self.blend.sigma_estimate_m,
                    "loss_estimate": self.blend.loss_estimate,
                }
            )
        return out
