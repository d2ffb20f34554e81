"""rotkit.identify: which convention produced a set of rotations (rotkit/identify.hpp).

The hypotheses, residuals, classes, words and convert arguments are the C++ library's (the same
answer as `rotkit identify`); this module only wraps them in small read-only objects.
Conventions: docs/CONVENTIONS.md §5b, docs/identify.md.
"""
from dataclasses import dataclass, field

import numpy as np

from . import _core, _rotkit


@dataclass(frozen=True)
class IdentifyCandidate:
    """One convention and how the data fit it. Text fields are "" where they do not apply
    (unit for quaternions, quat_order for Euler angles, ...); residual and tolerance are radians;
    class_id is shared by candidates that no data could tell apart; convert_args are the exact
    `rotkit convert` / `rotkit batch` arguments that read the unknown values under it."""
    family: str
    format: str
    unit: str
    angle_storage: str
    direction: str
    quat_order: str
    product: str
    layout: str
    frames: str
    residual: float
    tolerance: float
    consistent: bool
    class_id: int
    worst_pair: int
    convert_args: tuple
    convert_note: str
    words: str
    _hypothesis: object = field(repr=False, compare=False)

    def convert(self, unknown):
        """The rotkit.Rotation the unknown values describe under this convention (as its
        convert_args read them, a frame change composed). `unknown` is one row or (n, k) rows."""
        from ._rotation import Rotation
        u = np.asarray(unknown, dtype=np.float64)
        res = self._hypothesis.read(np.ascontiguousarray(u), _core.threads())
        R, status, _, invalid, _, first = res
        if invalid:
            raise _core.InvalidInput(f"unknown[{first}] does not read as {self.words}: "
                                     f"{_core.STATUS_NAMES[int(status[first])]}")
        R = R.reshape(-1, 3, 3)
        return Rotation.from_matrix(R[0] if u.ndim == 1 else R)


@dataclass(frozen=True)
class IdentifyClass:
    """Candidates that read every possible data the same (one fact under several names):
    members are indices into IdentifyResult.candidates, best first."""
    id: int
    consistent: bool
    residual: float
    members: tuple
    words: str


@dataclass(frozen=True)
class IdentifyResult:
    """The answer of rotkit.identify: candidates (consistent ones by residual, then the closest
    misses), their classes, the tolerance (radians) and why, and, when the data are ambiguous, a
    separating rotation ({"format", "known_values", "quat_xyzw", "splits_all", "classes_split",
    "words"}) whose pair would split the classes. `best` is candidates[0]; `convert(unknown)`
    reads unknown values under it (raises InvalidInput when nothing fits)."""
    family: str
    known: str
    pairs: int
    hypotheses: int
    tolerance: float
    tolerance_reason: str
    fits: bool
    consistent_count: int
    consistent_classes: int
    ambiguous: bool
    all_consistent: bool
    known_identity: bool
    truncated: bool
    summary: str
    candidates: tuple
    classes: tuple
    separating: object

    @property
    def best(self):
        return self.candidates[0]

    @property
    def convert_args(self):
        """The best candidate's convert arguments."""
        return self.best.convert_args

    def convert(self, unknown):
        """The rotkit.Rotation the unknown values describe under the convention that fits best."""
        if not self.fits:
            raise _core.InvalidInput(self.summary)
        return self.best.convert(unknown)


def identify(known, unknown, family, known_format=None, *, degrees=False, tolerance=None, frames=False):
    """Which convention of `family` ("euler", "quat", "matrix", "rotvec", "axis-angle") produced
    the values `unknown` ((k,) or (n, k)) of the rotations `known`: a rotkit.Rotation (one or n),
    or an array of rows in `known_format` (any rotkit format: "quat-xyzw", "euler-ZYX", "matrix",
    ...; angles in degrees with degrees=True). tolerance (radians) defaults to one from the
    data's precision (IdentifyResult.tolerance_reason says which); frames=True also tries a
    constant change of axes on either side. Returns an IdentifyResult; raises InvalidInput for
    bad input (a known value that is not a rotation, mismatched counts, an unknown family), with
    the library's message. Data that fit no convention are an answer: result.fits is False."""
    from ._rotation import Rotation
    if isinstance(known, Rotation):
        if known_format is not None:
            raise _core.InvalidInput("known_format is for an array of known values, not for a Rotation")
        known_format, values = "quat-xyzw", known.as_quat()
    else:
        if known_format is None:
            raise _core.InvalidInput("known is an array: name its format with known_format "
                                     "(e.g. \"quat-xyzw\", \"euler-ZYX\", \"matrix\")")
        values = known
    k = np.ascontiguousarray(np.asarray(values, dtype=np.float64))
    u = np.ascontiguousarray(np.asarray(unknown, dtype=np.float64))
    d = _rotkit.identify(known_format, k, u, family, -1.0 if tolerance is None else float(tolerance), bool(frames),
                         bool(degrees), _core.threads())
    candidates = tuple(IdentifyCandidate(
        family=c["family"], format=c["format"], unit=c["unit"], angle_storage=c["angle_storage"],
        direction=c["direction"], quat_order=c["quat_order"], product=c["product"], layout=c["layout"],
        frames=c["frames"], residual=c["residual"], tolerance=c["tolerance"], consistent=c["consistent"],
        class_id=c["class_id"], worst_pair=c["worst_pair"], convert_args=tuple(c["convert_args"]),
        convert_note=c["convert_note"], words=c["words"], _hypothesis=c["hypothesis"]) for c in d["candidates"])
    classes = tuple(IdentifyClass(id=c["id"], consistent=c["consistent"], residual=c["residual"],
                                  members=tuple(c["members"]), words=c["words"]) for c in d["classes"])
    return IdentifyResult(
        family=d["family"], known=d["known"], pairs=d["pairs"], hypotheses=d["hypotheses"], tolerance=d["tolerance"],
        tolerance_reason=d["tolerance_reason"], fits=d["fits"], consistent_count=d["consistent_count"],
        consistent_classes=d["consistent_classes"], ambiguous=d["ambiguous"], all_consistent=d["all_consistent"],
        known_identity=d["known_identity"], truncated=d["truncated"], summary=d["summary"], candidates=candidates,
        classes=classes, separating=d["separating"])
