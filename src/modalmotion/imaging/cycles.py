"""The cardiac cycle from a tracked size curve: period, ED and ES frames, beats.

End-diastole (ED) is the largest cavity of a beat and end-systole (ES) the
smallest that follows it. The period comes from the autocorrelation of the
size curve (its first peak after zero lag, between ``0.3`` and ``2`` s by
default, 30-200 beats a minute); the ED frames are the largest sizes at
least ``0.6`` period apart, and each ES the smallest size between its ED and
the next (or the end). An ED must be a local maximum past the first frame
(a clip that starts after ED has none there), and a beat whose systole the
clip cuts off is left out.
Frames flagged as unreliable can be left out.

Also the overlap measure used to compare a tracked region with a manual one
(:func:`dice`).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np

from modalmotion.errors import InputError

__all__ = ["Beat", "CardiacCycle", "cardiac_cycle", "dice"]


@dataclass(frozen=True)
class Beat:
    """One beat: its ED and ES frames and sizes, and the fractional change (%)."""

    ed: int
    es: int
    ed_size: float
    es_size: float

    @property
    def change_percent(self) -> float:
        """``100 (1 - ES / ED)``: ejection fraction (volumes) or FAC (areas)."""
        return float(100.0 * (1.0 - self.es_size / self.ed_size))


@dataclass(frozen=True)
class CardiacCycle:
    """Period (s) and the beats found in a size curve."""

    period: float
    beats: tuple[Beat, ...]

    def as_dict(self) -> dict[str, Any]:
        """JSON-ready fields."""
        return {
            "period_s": round(self.period, 4),
            "heart_rate_bpm": round(60.0 / self.period, 1),
            "beats": [
                {
                    "ed_frame": b.ed,
                    "es_frame": b.es,
                    "ed_size": round(b.ed_size, 3),
                    "es_size": round(b.es_size, 3),
                    "change_percent": round(b.change_percent, 2),
                }
                for b in self.beats
            ],
        }


def cardiac_cycle(
    sizes: Any,
    times: Any,
    *,
    period_range: tuple[float, float] = (0.3, 2.0),
    exclude: Any = (),
) -> CardiacCycle:
    """Find the period, the ED and the ES frames of a size curve.

    The period is the autocorrelation's peak; the EDs are the largest sizes
    at least 0.6 period apart that are local maxima rising at least
    :data:`MIN_PROMINENCE` of the size range above the lower of their two
    sides (within a period); each ES is the smallest size before the next ED.

    Parameters
    ----------
    sizes : array_like, shape (T,)
        Area (mm^2) or volume (mL) per frame.
    times : array_like, shape (T,)
        Seconds at each frame (increasing; need not be even).
    period_range : (float, float)
        Shortest and longest period (s) considered.
    exclude : iterable of int
        Frames left out (flagged as unreliable).

    Returns
    -------
    CardiacCycle
        With no beat when the curve is shorter than one period.
    """
    v = np.asarray(sizes, dtype=np.float64)
    t = np.asarray(times, dtype=np.float64)
    if v.ndim != 1 or t.shape != v.shape or len(v) < 4:
        raise InputError(
            f"sizes {v.shape} and times {t.shape} must be one value per frame, "
            "4 frames or more"
        )
    if not (np.all(np.isfinite(v)) and np.all(np.isfinite(t))):
        raise InputError("sizes and times must be finite")
    if not np.all(np.diff(t) > 0):
        raise InputError("times must increase")
    lo, hi = period_range
    # resample on an even grid for the autocorrelation
    step = float(np.median(np.diff(t)))
    grid = np.arange(t[0], t[-1] + 1e-9, step)
    even = np.interp(grid, t, v) - np.interp(grid, t, v).mean()
    corr = np.correlate(even, even, mode="full")[len(even) - 1 :]
    corr = corr / max(corr[0], 1e-300)
    lags = np.arange(len(corr)) * step
    window = (lags >= lo) & (lags <= min(hi, lags[-1] * 0.75))
    if not window.any():
        return CardiacCycle(period=float("nan"), beats=())
    candidates = np.nonzero(window)[0]
    best = candidates[int(np.argmax(corr[candidates]))]
    period = float(lags[best])
    bad = {int(i) for i in exclude}
    usable = np.array([i not in bad for i in range(len(v))])
    # ED: the largest sizes, at least 0.6 period apart
    order = np.argsort(-np.where(usable, v, -np.inf), kind="stable")
    ed: list[int] = []
    for i in order:
        if not usable[i]:
            break
        if all(abs(t[i] - t[j]) >= 0.6 * period for j in ed):
            ed.append(int(i))
    ed.sort()
    beats = []
    span_all = float(np.ptp(v[usable])) if usable.any() else 0.0
    for k, i in enumerate(ed):
        if i == 0 or v[i] < v[i - 1] or (i + 1 < len(v) and v[i] < v[i + 1]):
            continue  # no local maximum (a clip that starts after ED)
        if _prominence(v, t, usable, i, period) < MIN_PROMINENCE * span_all:
            continue  # a ripple (a clip that starts in systole), not a beat's ED
        end = ed[k + 1] if k + 1 < len(ed) else len(v)
        span = [j for j in range(i + 1, end) if usable[j]]
        if not span or t[span[-1]] - t[i] < 0.2 * period:
            continue
        j = min(span, key=lambda m: v[m])
        if j == span[-1] and end == len(v) and t[-1] - t[i] < 0.5 * period:
            continue  # the clip ends before this beat's systole does
        beats.append(Beat(ed=i, es=int(j), ed_size=float(v[i]), es_size=float(v[j])))
    return CardiacCycle(period=period, beats=tuple(beats))


MIN_PROMINENCE = 0.2
"""Least rise of an ED over the lower of its two sides, as a fraction of the range.

Each side is the smallest size within a period (cut at the clip's ends,
as ``scipy.signal.peak_prominences`` cuts at the data's): a period, not
half, since a real ED often sits on the plateau of diastasis, a little above
it after the atrial kick, and rises far above the ES before it. The real
echo clip starts in mid-systole; a 1 % ripple at its second frame was taken
for an ED (a "beat" of 14 %, 0.02 of the range); its true EDs rise by
0.51-0.87 of it.
"""


def _prominence(v: Any, t: Any, usable: Any, i: int, reach: float) -> float:
    """How far ``v[i]`` rises above the lower side's minimum within ``reach`` s."""
    near = usable & (np.abs(t - t[i]) <= reach)
    left = near & (np.arange(len(v)) < i)
    right = near & (np.arange(len(v)) > i)
    if not left.any() or not right.any():
        return 0.0
    return float(v[i] - max(v[left].min(), v[right].min()))


def dice(a: Any, b: Any) -> float:
    """Dice overlap ``2 |A & B| / (|A| + |B|)`` of two masks (1 if both are empty)."""
    x = np.asarray(a, dtype=bool)
    y = np.asarray(b, dtype=bool)
    if x.shape != y.shape:
        raise InputError(f"masks of shapes {x.shape} and {y.shape} differ")
    total = int(x.sum()) + int(y.sum())
    return 1.0 if total == 0 else float(2.0 * np.logical_and(x, y).sum() / total)
