"""Monte Carlo dispersion in chunks: reproducible to the last bit on one core, threads or a Dask cluster.

**Chunks and random streams.**  The samples are cut into chunks of :data:`CHUNK` (fixed: it does not
depend on the number of workers); chunk ``i`` draws its variates from its own stream,
``numpy.random.SeedSequence(seed).spawn(...)[i]`` (built directly as ``SeedSequence(seed,
spawn_key=(i,))``, the same object), so what a sample is depends only on the seed and its index.

**Exact reduction.**  Each chunk returns sums (of u − c, w − c, their squares and product, c a fixed
centre: the linear budget's mean), a 2-D histogram of integer counts and, for the first chunks, the sums
of the Sobol estimators; nothing of size ``samples``.  The float sums are added as exact rationals
(:class:`fractions.Fraction`: a float is a rational, their sum is exact), so the total is the same
whatever order the chunks come back in, and rounded to float once at the end.  A run of 1e8 samples holds
one chunk per worker and the running sums: memory does not grow with ``samples``.

**Backends.**  ``serial`` (the default: chunks one after the other, each evaluated over the integrator's
threads), ``threads`` (chunks shared out over Python threads) and ``dask`` (a ``dask.distributed`` client:
a local cluster of processes or an existing scheduler).  Dask re-runs the chunks of a worker lost mid-run;
since a chunk's result depends only on its index, the result is identical.  Bit-identity across machines
needs the same NumPy build and CPU kind (the last bit of a vectorised ``sin`` may differ between them).

**Statistics.**  Mean deviation (the sight correction), covariance, in-plane 1σ (per plane, and
sqrt(tr Σ / 2), the 1σ in a plane of any orientation, equal to both when the dispersion is round), CEP
(the median distance from the mean, from the 2-D histogram of ``BINS`` × ``BINS`` bins spanning ±8 budget
σ about the budget's mean), the 50 % and 95 % normal ellipses with the fraction of samples inside each,
and the first-order and total Sobol indices of each factor (Saltelli 2010 for the first order, Jansen 1999
for the total; the output is the impact vector, so the variances are traces over both planes), each with
its standard error (the delta method for the ratio of the estimator's mean to the output's variance, both
from the same base samples, so the variance's own sampling error counts): an index within about two
standard errors of 0, negative ones included, is 0 within sampling error.

Examples
--------
>>> from importlib.resources import files
>>> from rocket_sym.numeric.rocket import load_rocket
>>> from rocket_sym.numeric.sampling import build_model
>>> result = run(make_plan(build_model(load_rocket(files("rocket_sym.data") / "generic.toml")),
...                        samples=2000, seed=1, sobol_samples=0))
>>> result.samples, round(result.mean[1])
(2000, -44)
"""

from __future__ import annotations

import math
import sys
from dataclasses import dataclass, field
from fractions import Fraction

import numpy as np

from rocket_sym.numeric.linear_budget import Budget, linear_budget

__all__ = ["CHUNK", "CHUNKS", "SOBOL_SAMPLES", "BINS", "SPAN", "Plan", "ChunkResult", "Result", "make_plan", "chunk_seed", "run_chunk",
           "Reducer", "run", "SCATTER_POINTS"]

CHUNK = 2**14
"""Samples per chunk of the linear model (fixed, independent of the workers: the random streams are per chunk)."""

CHUNKS = {"linear": CHUNK, "rolling": 2**10, "full": 2**8}
"""Samples per chunk of each model (fixed per model: a rolled flight costs about 0.6 ms, a fuller one a few
ms, so smaller chunks keep the workers busy and the progress bar moving)."""

SOBOL_SAMPLES = {"linear": 8192, "rolling": 1024, "full": 256}
"""Default base samples of the Sobol estimators per model (each costs k + 1 more flights, k factors)."""

BINS = 256
"""Bins per axis of the 2-D histogram (CEP, ellipse fractions, histograms)."""

SPAN = 8.0
"""Half-width of the histogram, in the linear budget's σ of each axis."""

SCATTER_POINTS = 5000
"""Samples kept (from the first chunk) for the scatter figure."""


@dataclass(frozen=True)
class Plan:
    """What every chunk needs (picklable).

    Built by :func:`make_plan`; each worker gets the plan and a chunk's index (:func:`run_chunk`).

    Attributes
    ----------
    model : Model
        The rocket's sampling model (:func:`~rocket_sym.numeric.sampling.build_model`): SI floats only.
    samples, seed : int
        Samples of the run and its seed: a sample depends only on the seed and its index
        (:func:`chunk_seed`).
    sobol_samples : int
        Base samples of the Sobol estimators (the first ones of the run).
    centre : tuple
        (u, w) the sums are taken about, mils (the budget's mean).
    half_width : tuple
        Histogram half-widths (u, w), mils.
    chunk : int
        Samples per chunk (:data:`CHUNKS` of the model's kind).
    budget : Budget or None
        The linear budget the centre and widths come from.
    """

    model: object
    samples: int
    seed: int
    sobol_samples: int
    centre: tuple
    half_width: tuple
    chunk: int = CHUNK
    budget: Budget | None = None

    @property
    def chunks(self) -> int:
        """Number of chunks."""
        return -(-self.samples // self.chunk)


def make_plan(model, samples: int, seed: int, sobol_samples: int | None = None,
              budget: Budget | None = None) -> Plan:
    """A run's plan: the grid of the histogram from the linear budget.

    Parameters
    ----------
    model : Model
        From :func:`~rocket_sym.numeric.sampling.build_model`.
    samples : int
        >= 1.
    seed : int
        >= 0.
    sobol_samples : int, optional
        Default ``min(samples, SOBOL_SAMPLES[model.kind])`` (8192 for the linear model); 0 for none.
    budget : Budget, optional
        :func:`~rocket_sym.numeric.linear_budget.linear_budget` of ``model`` when omitted.

    Returns
    -------
    Plan
        The histogram about the budget's mean: on each axis :data:`SPAN` of the budget's σ, but no less
        than a quarter of the larger σ (nor 1e-3 mils).
    """
    budget = linear_budget(model) if budget is None else budget
    sigma = np.sqrt(np.clip(np.diag(budget.covariance), 0, None))
    floor = max(1e-3, 0.25 * float(sigma.max()))
    half = tuple(float(max(SPAN * s, floor)) for s in sigma)
    kind = getattr(model, "kind", "linear")
    default = SOBOL_SAMPLES[kind]
    sobol = min(samples, default) if sobol_samples is None else min(samples, sobol_samples)
    return Plan(model, int(samples), int(seed), int(sobol), tuple(float(c) for c in budget.mean), half,
                chunk=CHUNKS[kind], budget=budget)


def chunk_seed(seed: int, index: int) -> np.random.SeedSequence:
    """The random stream of chunk ``index``: ``SeedSequence(seed).spawn(index + 1)[index]``.

    Parameters
    ----------
    seed : int
        The run's seed (``--seed``).
    index : int
        The chunk's index, from 0.

    Examples
    --------
    >>> a = chunk_seed(7, 3).generate_state(2)
    >>> b = np.random.SeedSequence(7).spawn(4)[3].generate_state(2)
    >>> bool((a == b).all())
    True
    """
    return np.random.SeedSequence(seed, spawn_key=(index,))


@dataclass
class ChunkResult:
    """Sums of one chunk (floats and integer counts; no per-sample arrays but the scatter of chunk 0)."""

    index: int
    n: int
    sums: dict
    histogram: np.ndarray
    outside: int
    sobol: dict = field(default_factory=dict)
    scatter: np.ndarray | None = None


SUMS = ("u", "w", "uu", "ww", "uw", "uuu", "www", "uuuu", "wwww", "uuw", "uww", "uuww")
"""Power sums of u − c and w − c a chunk returns (for the moments up to the fourth)."""


def _sums(du: np.ndarray, dw: np.ndarray) -> dict:
    u2, w2 = du * du, dw * dw
    return {"u": float(du.sum()), "w": float(dw.sum()), "uu": float(u2.sum()), "ww": float(w2.sum()),
            "uw": float((du * dw).sum()), "uuu": float((u2 * du).sum()), "www": float((w2 * dw).sum()),
            "uuuu": float((u2 * u2).sum()), "wwww": float((w2 * w2).sum()), "uuw": float((u2 * dw).sum()),
            "uww": float((du * w2).sum()), "uuww": float((u2 * w2).sum())}


def run_chunk(plan: Plan, index: int) -> ChunkResult:
    """Compute chunk ``index`` of a run.

    Parameters
    ----------
    plan : Plan
    index : int

    Returns
    -------
    ChunkResult
    """
    start = index * plan.chunk
    n = min(plan.chunk, plan.samples - start)
    stream_a, stream_b = chunk_seed(plan.seed, index).spawn(2)
    model = plan.model
    variates = model.draw(np.random.default_rng(stream_a), n)
    u, w = model.impact(variates, start)
    du, dw = u - plan.centre[0], w - plan.centre[1]
    edges = [np.linspace(c - h, c + h, BINS + 1) for c, h in zip(plan.centre, plan.half_width)]
    histogram, _, _ = np.histogram2d(u, w, bins=edges)
    counts = histogram.astype(np.int64)
    result = ChunkResult(index, n, _sums(du, dw), counts, int(n - counts.sum()))
    m = min(n, plan.sobol_samples - start)
    if m > 0 and model.factors:
        result.sobol = _sobol_sums(plan, variates[:, :m], du[:m], dw[:m], np.random.default_rng(stream_b), start)
    if index == 0:
        result.scatter = np.stack([u[:SCATTER_POINTS], w[:SCATTER_POINTS]])
    return result


def _sobol_sums(plan: Plan, a: np.ndarray, du: np.ndarray, dw: np.ndarray, rng, start: int) -> dict:
    """Sums of the Saltelli (first-order) and Jansen (total) estimators over one chunk's base samples."""
    model = plan.model
    m = a.shape[1]
    b = model.draw(rng, m)
    blocks = [b]
    slices = model.slices()
    for f in model.factors:
        ab = a.copy()
        ab[slices[f.name]] = b[slices[f.name]]
        blocks.append(ab)
    u, w = model.impact(np.concatenate(blocks, axis=1), start)
    u = (u - plan.centre[0]).reshape(len(blocks), m)
    w = (w - plan.centre[1]).reshape(len(blocks), m)
    # Per base sample, the variance's own terms (for the indices' errors): a = (|z_A|² + |z_B|²)/2 and
    # s = z_A + z_B, so that the variance's influence term is a − μ·s once the mean μ is known.
    a_j = (du**2 + dw**2 + u[0] ** 2 + w[0] ** 2) / 2
    s_u, s_w = du + u[0], dw + w[0]
    pair = {"a": a_j.sum(), "aa": (a_j * a_j).sum(), "as_u": (a_j * s_u).sum(), "as_w": (a_j * s_w).sum(),
            "s_u": s_u.sum(), "s_w": s_w.sum(), "s_us_u": (s_u * s_u).sum(), "s_ws_w": (s_w * s_w).sum(),
            "s_us_w": (s_u * s_w).sum()}
    out = {"n": m, "A": _sums(du, dw), "B": _sums(u[0], w[0]), "pair": {k: float(v) for k, v in pair.items()}}
    for i, f in enumerate(model.factors, start=1):
        for key, t in (("first", u[0] * (u[i] - du) + w[0] * (w[i] - dw)),
                       ("total", (du - u[i]) ** 2 + (dw - w[i]) ** 2)):
            out.setdefault(f.name, {}).update({
                key: float(t.sum()), key + "2": float((t * t).sum()), key + "_a": float((t * a_j).sum()),
                key + "_s_u": float((t * s_u).sum()), key + "_s_w": float((t * s_w).sum())})
    return out


class Reducer:
    """Adds chunk results exactly, in any order (rational sums of the floats, integer counts).

    Parameters
    ----------
    plan : Plan
    """

    def __init__(self, plan: Plan):
        self.plan = plan
        self.n = 0
        self.sums = {k: Fraction(0) for k in SUMS}
        self.histogram = np.zeros((BINS, BINS), dtype=np.int64)
        self.outside = 0
        self.sobol_n = 0
        self.sobol = {}
        self.scatter = None
        self.seen = set()

    def add(self, r: ChunkResult) -> None:
        """Add one chunk's result (each index once)."""
        if r.index in self.seen:
            raise ValueError(f"chunk {r.index} added twice")
        self.seen.add(r.index)
        self.n += r.n
        for k, v in r.sums.items():
            self.sums[k] += Fraction(v)
        self.histogram += r.histogram
        self.outside += r.outside
        if r.sobol:
            self.sobol_n += r.sobol["n"]
            for name, part in r.sobol.items():
                if name == "n":
                    continue
                into = self.sobol.setdefault(name, {k: Fraction(0) for k in part})
                for k, v in part.items():
                    into[k] += Fraction(v)
        if r.scatter is not None:
            self.scatter = r.scatter

    def result(self, budget: Budget) -> "Result":
        """The statistics, once every chunk is in."""
        if len(self.seen) != self.plan.chunks:
            raise ValueError(f"{len(self.seen)} of {self.plan.chunks} chunks reduced")
        n = self.n
        s = self.sums
        mu = (s["u"] / n, s["w"] / n)
        cov = [[s["uu"] / n - mu[0] ** 2, s["uw"] / n - mu[0] * mu[1]],
               [s["uw"] / n - mu[0] * mu[1], s["ww"] / n - mu[1] ** 2]]
        bessel = Fraction(n, n - 1) if n > 1 else Fraction(1)
        covariance = np.array([[float(c * bessel) for c in row] for row in cov])
        mean = np.array([float(self.plan.centre[0] + mu[0]), float(self.plan.centre[1] + mu[1])])
        return Result(self.plan, mean, covariance, self.histogram, self.outside, self._indices(),
                      self.sobol_n, self.scatter, budget, self._moments(mu))

    def _moments(self, mu) -> dict:
        """Central moments about the sample mean, exactly from the power sums (then rounded)."""
        n, s = self.n, {k: v / self.n for k, v in self.sums.items()}
        a, b = mu
        out = {}
        for plane, x, m in (("horizontal", "u", a), ("vertical", "w", b)):
            m2 = s[x * 2] - m**2
            m3 = s[x * 3] - 3 * m * s[x * 2] + 2 * m**3
            m4 = s[x * 4] - 4 * m * s[x * 3] + 6 * m**2 * s[x * 2] - 3 * m**4
            out[plane] = {"m2": float(m2), "m3": float(m3), "m4": float(m4)}
        # E[(u − a)²(w − b)²], for the sampling error of tr Σ
        uuww = (s["uuww"] - 2 * b * s["uuw"] - 2 * a * s["uww"] + b**2 * s["uu"] + a**2 * s["ww"]
                + 4 * a * b * s["uw"] - 3 * a**2 * b**2)
        out["uuww"] = float(uuww)
        out["n"] = n
        return out

    def _indices(self) -> dict:
        if not self.sobol:
            return {}
        m = self.sobol_n
        a, b = self.sobol["A"], self.sobol["B"]
        # Var of the output (trace over u and w) from both base matrices: 2m samples.
        mean_u = (a["u"] + b["u"]) / (2 * m)
        mean_w = (a["w"] + b["w"]) / (2 * m)
        variance = (a["uu"] + b["uu"] + a["ww"] + b["ww"]) / (2 * m) - mean_u**2 - mean_w**2
        p = self.sobol["pair"]
        # The variance's influence terms q = a − μ·s: their sum and the sum of their squares.
        q = p["a"] - mean_u * p["s_u"] - mean_w * p["s_w"]
        qq = (p["aa"] - 2 * (mean_u * p["as_u"] + mean_w * p["as_w"]) + mean_u**2 * p["s_us_u"]
              + 2 * mean_u * mean_w * p["s_us_w"] + mean_w**2 * p["s_ws_w"])
        out = {}
        for f in self.plan.model.factors:
            part = self.sobol[f.name]
            entry = {}
            for key, name, scale in (("first", "first_order", Fraction(1)), ("total", "total", Fraction(1, 2))):
                t, tt = scale * part[key], scale**2 * part[key + "2"]
                tq = scale * (part[key + "_a"] - mean_u * part[key + "_s_u"] - mean_w * part[key + "_s_w"])
                index = t / m / variance if variance else Fraction(0)
                entry[name] = float(index)
                entry[name + "_error"] = _ratio_error(t, tt, tq, q, qq, m, variance, index)
            out[f.name] = entry
        return out


def _ratio_error(t, tt, tq, q, qq, m: int, variance, index) -> float | None:
    """The standard error of ``index = mean(t) / variance`` by the delta method.

    ``t`` are the estimator's terms and ``q`` the variance's influence terms over the same ``m`` base
    samples (sums, sums of squares and of products), so the variance's own sampling error and its
    correlation with the estimator's are counted: Var ≈ (Var t − 2 S Cov(t, q) + S² Var q) / (m V²).
    None when ``m`` < 2 (no spread to measure) or the variance is 0.
    """
    if m < 2 or not variance:
        return None
    var_t, cov, var_q = ((xy - x * y / m) / (m - 1) for x, y, xy in ((t, t, tt), (t, q, tq), (q, q, qq)))
    spread = var_t - 2 * index * cov + index**2 * var_q
    return math.sqrt(max(float(spread), 0.0) / m) / abs(float(variance))


@dataclass(frozen=True)
class Result:
    """A run's statistics (see the module's docstring); rendering is in ``rocket_sym.commands.montecarlo``."""

    plan: Plan
    mean: np.ndarray
    covariance: np.ndarray
    histogram: np.ndarray
    outside: int
    sobol: dict
    sobol_samples: int
    scatter: np.ndarray | None
    budget: Budget
    moments: dict = field(default_factory=dict)

    @property
    def samples(self) -> int:
        """Number of samples."""
        return self.plan.samples

    @property
    def sigma(self) -> np.ndarray:
        """1σ of u and w, mils."""
        return np.sqrt(np.diag(self.covariance))

    @property
    def dispersion(self) -> float:
        """sqrt(tr Σ / 2): the in-plane 1σ in a plane of any orientation (each plane's when round)."""
        return math.sqrt(np.trace(self.covariance) / 2)

    def shape(self) -> dict:
        """Skewness m₃/m₂^(3/2) and kurtosis m₄/m₂² (3 for a normal, 1.5 for a ring's projection) per plane."""
        out = {}
        for plane in ("horizontal", "vertical"):
            m = self.moments[plane]
            out[plane] = ({"skewness": m["m3"] / m["m2"] ** 1.5, "kurtosis": m["m4"] / m["m2"] ** 2}
                          if m["m2"] > 0 else {"skewness": 0.0, "kurtosis": 0.0})
        return out

    def error_of_dispersion(self) -> float:
        """1σ of the estimate of :attr:`dispersion`, from the sample's own fourth moments.

        D² = (s_u² + s_w²)/2; Var(s²) ≈ (m₄ − m₂²)/N for each plane and Cov(s_u², s_w²) ≈
        (E[u²w²] − m₂ᵤ m₂ᵥ)/N (central moments), so Var(D) ≈ Var(D²)/(4D²).  For normal samples in one
        plane this is the familiar σ/√(2N).
        """
        m, n = self.moments, self.samples
        u, w = m["horizontal"], m["vertical"]
        var_d2 = ((u["m4"] - u["m2"] ** 2) + (w["m4"] - w["m2"] ** 2)
                  + 2 * (m["uuww"] - u["m2"] * w["m2"])) / (4 * n)
        d = self.dispersion
        return math.sqrt(max(var_d2, 0.0)) / (2 * d) if d > 0 else 0.0

    def bin_centres(self):
        """Centres of the histogram's bins, u and w (1-D each)."""
        out = []
        for c, h in zip(self.plan.centre, self.plan.half_width):
            edges = np.linspace(c - h, c + h, BINS + 1)
            out.append((edges[:-1] + edges[1:]) / 2)
        return out

    def cep(self) -> float | None:
        """Median distance from the mean (from the histogram; None if over half the samples fall outside)."""
        cu, cw = self.bin_centres()
        r = np.hypot(cu[:, None] - self.mean[0], cw[None, :] - self.mean[1]).ravel()
        counts = self.histogram.ravel()
        order = np.argsort(r, kind="stable")
        cumulative = np.cumsum(counts[order])
        half = self.samples / 2
        if cumulative[-1] < half:
            return None
        k = int(np.searchsorted(cumulative, half))
        below = cumulative[k - 1] if k else 0
        r_low = r[order][k - 1] if k else 0.0
        fraction = (half - below) / counts[order][k]
        return float(r_low + fraction * (r[order][k] - r_low))

    def fraction_inside(self, probability: float) -> float:
        """Fraction of the samples inside the normal ellipse of ``probability`` of this covariance."""
        cu, cw = self.bin_centres()
        du, dw = np.meshgrid(cu - self.mean[0], cw - self.mean[1], indexing="ij")
        inverse = np.linalg.pinv(self.covariance)
        d2 = inverse[0, 0] * du**2 + 2 * inverse[0, 1] * du * dw + inverse[1, 1] * dw**2
        return float(self.histogram[d2 <= -2 * math.log(1 - probability)].sum() / self.samples)


def _progress(done: int, total: int, stream) -> None:
    width = 30
    filled = width * done // total
    stream.write(f"\rmontecarlo [{'#' * filled}{'.' * (width - filled)}] {done}/{total} chunks")
    if done == total:
        stream.write("\n")
    stream.flush()


def run(plan: Plan, backend: str = "serial", workers: int = 1, client=None, progress: bool | None = None,
        on_result=None, budget: Budget | None = None) -> Result:
    """Run every chunk of a plan and reduce the results as they come.

    Parameters
    ----------
    plan : Plan
    backend : str
        ``"serial"``, ``"threads"`` or ``"dask"``.
    workers : int
        Threads for ``"threads"``; ignored otherwise.
    client : distributed.Client, optional
        For ``"dask"`` (see :mod:`rocket_sym.numeric.cluster`).
    progress : bool, optional
        A progress bar on stderr; default: when stderr is a terminal.
    on_result : callable, optional
        Called with each chunk index as its result is reduced (tests kill a worker from here).
    budget : Budget, optional
        The plan's linear budget (computed when omitted).

    Returns
    -------
    Result
    """
    if budget is None:
        budget = plan.budget if plan.budget is not None else linear_budget(plan.model)
    show = sys.stderr.isatty() if progress is None else progress
    reducer = Reducer(plan)
    total = plan.chunks

    def take(result):
        reducer.add(result)
        if show:
            _progress(len(reducer.seen), total, sys.stderr)
        if on_result is not None:
            on_result(result.index)

    if backend == "serial":
        for i in range(total):
            take(run_chunk(plan, i))
    elif backend == "threads":
        from concurrent.futures import FIRST_COMPLETED, ThreadPoolExecutor, wait

        with ThreadPoolExecutor(max_workers=workers) as pool:
            pending, next_index = set(), 0
            while next_index < total or pending:
                while next_index < total and len(pending) < 2 * workers:
                    pending.add(pool.submit(run_chunk, plan, next_index))
                    next_index += 1
                done, pending = wait(pending, return_when=FIRST_COMPLETED)
                for future in done:
                    take(future.result())
    elif backend == "dask":
        from rocket_sym.numeric.cluster import map_chunks

        for result in map_chunks(client, plan, total):
            take(result)
    else:
        raise ValueError(f"unknown backend {backend!r}")
    return reducer.result(budget)

