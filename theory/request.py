"""What a claim asks of the simulations where numbers must decide: a typed request.

theory names the observables, the scenes (p values, v_i, N: the numbers of the claim's
transcription) and the comparison; verification/decide/verdicts.py answers each request by its kind:

* ``fit``: one fitted exponent of the paper (text after [HJK eq. 19]) reproduced;
* ``agreement-up-to``: measured exponents agree with theory at every listed p (Fig. 3);
* ``deviation-at-large-p``: at large p the grain velocity deviates more than the displacement;
* ``cause-is-nonlinearity``: the deviation vanishes where the chain is linear (weak impulse);
* ``exponent-over-p``: an exponent of [HJK eq. 15] [HJK eq. 16] [HJK eq. 17] [HJK eq. 18]
  across p, against the paper's and an alternative derivation (decided symbolically; the
  request says which simulations would show it);
* ``impulse-regime``: the paper's laws hold over a range of impulses (``impulses``, at the
  scenes' p): where they stop and what takes over;
* ``integrator-error``: how far the integrator's error moves the fitted exponents, against
  the paper's smallest quoted error;
* ``leading-signal``: the leading displacement peak is the leading velocity pulse integrated
  over its duration (Fig. 1): A_max ~ v_max T_max, in the fitted exponents;
* ``dispersive-conserving``: the vertical chain's pulse disperses while energy is conserved
  and momentum only until the wall (the chain without gravity, g = 0, beside it);
* ``horizontal-soliton``: the chain without gravity (g = 0) carries a solitary wave of
  constant speed and shape with Nesterenko's speed law, the vertical one does not;
* ``asymptotic-exponent``: an exponent claim's law as h -> infinity (design.md: the laws are
  statements as h -> infinity): the exponents X_inf of its observables at its p values, from
  depth studies (verification/measure/depth.py), against the paper's law and the alternatives.
  ``asymptotic_requests`` makes one per exponent claim, beside its request at the paper's depth.
"""

from __future__ import annotations

from dataclasses import asdict, dataclass

KINDS = ("fit", "agreement-up-to", "deviation-at-large-p", "cause-is-nonlinearity",
         "exponent-over-p", "impulse-regime", "integrator-error", "dispersive-conserving",
         "horizontal-soliton", "leading-signal", "asymptotic-exponent")

ASSERTS = ("law", "deviation")
# the kinds whose claims assert depth exponents: each also gets an asymptotic-exponent request
EXPONENT_KINDS = ("fit", "agreement-up-to", "deviation-at-large-p", "exponent-over-p")
# exponent claims without a request at the paper's depth (their verdict is symbolic): the
# observables whose exponents they assert, judged over DEPTH_P
EXPONENT_CLAIMS = {
    "abstract:displacement": ("A_max",), "abstract:grain-velocity": ("v_max",),
    "abstract:combinations": ("T_max", "N_lead"), "eq10": ("A_max",),
    "text:wavelength-independent-of-p": ("N_lead",),
    "text:fit-agreement": ("A_max", "v_max", "T_max", "N_lead"),
    "text:fig2-caption": ("A_max", "v_max"),
}
FIT_AGREEMENT_P = {"text:fit-agreement": (1.5,), "text:fig2-caption": (1.5,)}  # the text's p
# the depth study's p grid for claims over all p (issue 12's list: p = 1 exact, p = 3
# logarithmic, and the large p of Fig. 3's deviation)
DEPTH_P = (1.0, 1.25, 1.5, 2.0, 2.5, 3.0, 4.0, 6.0)
# the depth the laws ask for: as deep as a study can afford (verification may run shallower and
# says so); the impulse is the paper's (text:weak-impulse), as in the claims' requests at the
# paper's depth, so the two verdicts differ only in depth
DEPTH_N = 10**5


@dataclass(frozen=True)
class Scenes:
    """The simulations a request needs: every p at one impulse and chain length."""

    p_values: tuple[float, ...]
    v_i: float
    N: int

    def __post_init__(self) -> None:
        if not self.p_values or self.v_i <= 0 or self.N < 2:
            raise ValueError(f"scenes need p values, v_i > 0 and N >= 2, got {self}")


@dataclass(frozen=True)
class PaperFit:
    """The paper's fitted exponent with its error, and theory's exponent at the same p."""

    value: float
    err: float
    theory: float
    exponent: str


@dataclass(frozen=True)
class NumericRequest:
    """One question for the harness: which observables, which scenes, which comparison."""

    kind: str
    observables: tuple[str, ...]
    scenes: Scenes
    theory: str = "paper"
    alternative: str | None = None
    paper_fit: PaperFit | None = None
    cause: str | None = None
    impulses: tuple[float, ...] = ()  # an impulse-regime request: the v_i to scan
    # an asymptotic-exponent request: what the claim asserts of the paper's law, that it
    # holds ("law") or that the grain velocity deviates from it at large p ("deviation")
    asserts: str = "law"

    def __post_init__(self) -> None:
        if self.kind not in KINDS:
            raise ValueError(f"request kind must be one of {KINDS}, got {self.kind!r}")
        if not self.observables:
            raise ValueError("a request names at least one observable")
        if self.kind == "fit" and (self.paper_fit is None or len(self.scenes.p_values) != 1
                                   or len(self.observables) != 1):
            raise ValueError("a fit request is one observable at one p with the paper's fit")
        if self.kind == "cause-is-nonlinearity" and not self.cause:
            raise ValueError("a cause request names the cause")
        if self.asserts not in ASSERTS:
            raise ValueError(f"a request asserts one of {ASSERTS}, got {self.asserts!r}")
        if self.kind == "impulse-regime" and (len(self.impulses) < 2
                                              or min(self.impulses) <= 0):
            raise ValueError("an impulse-regime request scans at least two impulses v_i > 0")

    def to_json(self) -> dict:
        return asdict(self)

    @classmethod
    def from_json(cls, doc: dict) -> NumericRequest:
        fit = doc.get("paper_fit")
        scenes = doc["scenes"]
        return cls(doc["kind"], tuple(doc["observables"]),
                   Scenes(tuple(scenes["p_values"]), scenes["v_i"], scenes["N"]),
                   doc.get("theory", "paper"), doc.get("alternative"),
                   PaperFit(**fit) if fit else None, doc.get("cause"),
                   tuple(doc.get("impulses", ())), doc.get("asserts", "law"))


def paper_impulse() -> float:
    """The paper's impulse v_i as transcribed (text:weak-impulse)."""
    from theory.claims import by_id

    return float(by_id()["text:weak-impulse"].asserted["v_i"])


def asymptotic_request(claim_id: str, request: NumericRequest | None,
                       v_i: float | None = None) -> NumericRequest | None:
    """The asymptotic-exponent request of one exponent claim (None: not an exponent claim):
    the observables and p values of its request at the paper's depth, or of EXPONENT_CLAIMS,
    at the impulse ``v_i`` (default: its request's, else the paper's)."""
    if request is not None and request.kind in EXPONENT_KINDS:
        observables, ps = request.observables, request.scenes.p_values
        v_i = request.scenes.v_i if v_i is None else v_i
    elif claim_id in EXPONENT_CLAIMS:
        observables, ps = EXPONENT_CLAIMS[claim_id], FIT_AGREEMENT_P.get(claim_id, DEPTH_P)
    else:
        return None
    asserts = "deviation" if request is not None and request.kind == "deviation-at-large-p" \
        else "law"
    return NumericRequest("asymptotic-exponent", tuple(observables),
                          Scenes(tuple(float(q) for q in ps),
                                 paper_impulse() if v_i is None else float(v_i), DEPTH_N),
                          asserts=asserts)


def asymptotic_requests(verdicts) -> dict[str, NumericRequest]:
    """{claim id: asymptotic-exponent request} for every exponent claim of ``verdicts``."""
    out = {}
    for v in verdicts:
        req = asymptotic_request(v.claim_id, v.request)
        if req is not None:
            out[v.claim_id] = req
    return out
