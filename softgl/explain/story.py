"""What ``ctx.explain(x, y)`` returns: the story of one pixel, as a report a person reads
(``str(story)``) and as JSON (``story.to_dict()``, the form the README documents)."""
import math

import numpy as np

_NO_TESTS = ("clear", "overwrite", "stencil")


def _f(v, n=3):
    return f"{v:.{n}f}"


def _vec(v, n=3):
    return "(" + ", ".join(_f(float(c), n) for c in v) + ")"


def _bytes(v):
    return "(" + ", ".join(str(int(c)) for c in v) + ")"


def _public(obj):
    """The JSON form: keys starting with '_' are the report's own details."""
    if isinstance(obj, dict):
        return {k: _public(v) for k, v in obj.items() if not k.startswith("_")}
    if isinstance(obj, list):
        return [_public(v) for v in obj]
    return obj


class Fragment:
    """One event at the pixel: a fragment of a draw, a pixel rectangle's fragment, or a clear."""

    def __init__(self, entry, primitive, story):
        self.draw = entry.number
        self.call = entry.call or entry.through
        self.through = entry.through
        self.source = entry.source
        self.stack = getattr(entry, "stack", ())
        self.primitive = primitive
        self.index = None
        self.shading = None
        self.face = None
        self.depth = None
        self.tests = {} if primitive in _NO_TESTS else \
            {"scissor": True, "alpha": None, "stencil": None, "depth": None}
        self.checks = {}
        self.written = False
        self.color = None
        self.result = None
        self.after = None
        self.lighting = None
        self.fog = None
        self.texture = None          # texturing and the colour sum (replay.texture_step)
        self.blend = None
        self.clear = None
        self.visible = None

    def to_dict(self):
        out = {"draw": self.draw, "call": self.call, "source": self.source,
               "primitive": self.primitive, "index": self.index, "shading": self.shading,
               "depth": None if self.depth is None else float(self.depth),
               "tests": {k: v for k, v in self.tests.items() if k != "stipple"},
               "written": bool(self.written),
               "color": None if self.color is None else [float(c) for c in self.color],
               "result": None if self.result is None else [int(c) for c in self.result],
               "lighting": _public(self.lighting)}
        if "stipple" in self.tests:
            out["tests"]["stipple"] = self.tests["stipple"]
        if self.texture is not None:
            out["texture"] = _public(self.texture)
        if self.fog is not None:
            out["fog"] = {"factor": self.fog["factor"], "coordinate": float(self.fog["coordinate"]),
                          "before": [float(c) for c in self.fog["before"]]}
        return out


class Story:
    """The story of window pixel (x, y): its bytes and every event that touched it."""

    def __init__(self, frame, x, y):
        self.x, self.y = x, y
        self.width, self.height = frame.width, frame.height
        self.color = [int(v) for v in frame.color[y, x]]
        self.final_depth = int(frame.depth[y, x])
        self.final_stencil = int(frame.stencil[y, x])
        self.dropped = frame.dropped
        self.fragments = []
        self.base = None
        self.replayed = None

    def finish(self):
        self.consistent = self.replayed is not None and self.replayed[0] == self.color

    def to_dict(self):
        return {"pixel": [self.x, self.y], "color": list(self.color),
                "fragments": [f.to_dict() for f in self.fragments]}

    # --- the report ---------------------------------------------------------------------
    def __str__(self):
        lines = [f"Pixel ({self.x}, {self.y}) of the {self.width}x{self.height} window is RGBA "
                 f"{_bytes(self.color)}."]
        events = self.fragments
        frags = [f for f in events if f.primitive not in _NO_TESTS]
        if not events:
            lines.append("Nothing was drawn at this pixel since the frame began: it holds what "
                         "the buffers held then.")
        else:
            lines.append(f"{len(frags)} fragment{'s' * (len(frags) != 1)} reached it"
                         f"{' (and ' + str(len(events) - len(frags)) + ' other write' + 's' * (len(events) - len(frags) != 1) + ')' if len(events) != len(frags) else ''}"
                         ", in draw order:")
        for i, f in enumerate(events, 1):
            lines.append("")
            lines.extend(_event(i, f))
        written = [f for f in events if f.written]
        lines.append("")
        if written:
            last = written[-1]
            lines.append(f"So the pixel's colour comes from event {events.index(last) + 1} "
                         f"({last.call or last.primitive}{' at ' + last.source if last.source else ''})"
                         + (" and what was blended under it." if last.blend and last.blend[0] == "blend"
                            else "."))
        if not getattr(self, "consistent", True):
            lines.append(f"Note: replaying the record gives {_bytes(self.replayed[0])}, not the "
                         "pixel's bytes: something the record does not hold changed it.")
        if self.dropped:
            lines.append(f"(The record of this frame starts after {self.dropped} earlier "
                         "entries, dropped to keep its memory bounded.)")
        return "\n".join(lines)

    __repr__ = __str__


def _where(f):
    call = f.call or "?"
    if f.through and f.through != f.call:
        call = f"{call} (drawn by {f.through})"
    if not f.source:
        return call
    out = f"{call} at {f.source}"
    if f.stack:
        out += f" in {f.stack[0][1]}()" + "".join(f", called from {line} in {fn}()"
                                                 for line, fn in f.stack[1:3]
                                                 if fn != "<module>")
    return out


def _event(i, f):
    head = f"{i}. "
    pad = " " * len(head)
    if f.primitive == "clear":
        c = f.clear
        what = []
        if c["color"] is not None:
            what.append(f"colour {_vec(c['color'], 2)}")
        if c["depth"] is not None:
            what.append(f"depth {c['depth']:g}")
        if c["stencil"] is not None:
            what.append(f"stencil {c['stencil']}")
        return [f"{head}{_where(f)} cleared {', '.join(what) or 'nothing'}: the pixel is "
                f"{_bytes(f.result)}, depth {f.after[0] / 16777215:.4f}, stencil {f.after[1]}."]
    if f.primitive == "overwrite":
        return [f"{head}{_where(f)} wrote the pixel from the accumulation buffer: it is now "
                f"{_bytes(f.result)}."]
    if f.primitive == "stencil":
        return [f"{head}{_where(f)} wrote stencil {f.after[1]} into the pixel."]
    kind = {"triangle": "triangle", "line": "line", "point": "point", "pixels": "pixel",
            "bitmap": "bitmap bit"}[f.primitive]
    out = [f"{head}Draw {f.draw}: {_where(f)}: {kind} {f.index}"
           + ({"unlit": ", unlit (lighting off)", None: ""}.get(f.shading, f", {f.shading} shading"))
           + (f", {f.face} face" if f.face and f.primitive == "triangle" else "")
           + (f", window depth {f.depth:.6f}" if f.depth is not None else "") + "."]
    t, ch = f.tests, f.checks
    if t.get("scissor") is False:
        out.append(pad + "It lies outside the scissor box: no fragment (the scissor test fails).")
        return out
    if t.get("stipple") is False:
        out.append(pad + "The polygon stipple pattern has a 0 bit here: no fragment.")
        return out
    if f.color is not None:
        out.append(pad + f"Its colour: {_vec(f.color)}" +
                   (f" (before fog {_vec(f.fog['before'])}; fog factor {f.fog['factor']:.3f} at "
                    f"distance {f.fog['coordinate']:.3f})" if f.fog else "") + ".")
    if f.lighting is not None:
        out.extend(_lighting(f.lighting, pad, f.primitive))
    if f.texture is not None:
        out.extend(_texture(f.texture, pad))
    out.extend(_tests(f, pad))
    return out


def _tests(f, pad):
    t, ch = f.tests, f.checks
    out = []
    parts = []
    if "alpha" in ch:
        a, func, ref = ch["alpha"]
        parts.append(f"alpha test {a:.3f} {func[3:]} {ref:.3f}: {'passed' if t['alpha'] else 'FAILED'}")
    if "stencil" in ch:
        ref, func, s, m, op, new = ch["stencil"]
        parts.append(f"stencil test ref {ref} {func[3:]} stored {s} (mask 0x{m:02X}): "
                     f"{'passed' if t['stencil'] else 'FAILED'}, {op[3:]}"
                     f" -> stencil {new}")
    if "depth" in ch:
        z, func, stored = ch["depth"]
        parts.append(f"depth test {z / 16777215:.6f} {func[3:]} stored {stored / 16777215:.6f}: "
                     f"{'passed' if t['depth'] else 'FAILED'}"
                     + (" (depth written)" if ch.get("depth_written") else ""))
    if parts:
        out.append(pad + "Tests: " + "; ".join(parts) + ".")
    elif f.primitive not in ("clear",) and t and all(v in (True, None) for v in t.values()):
        out.append(pad + "No fragment test is enabled.")
    if ch.get("shaded_after_visibility"):
        out.append(pad + "It won this draw's depth pass (GL_PHONG_WIN shades only the fragment that"
                   " wins), so it was lit and written.")
    elif f.visible and not f.written:
        out.append(pad + "It passed the depth pass, but a later triangle of the same draw won it.")
    if f.blend is not None and f.written:
        if f.blend[0] == "blend":
            _, sf, df, eq, src, dst = f.blend
            out.append(pad + f"Blended ({eq[3:]}): source {_vec(src)} x {sf[3:]} with the pixel "
                       f"{_vec(dst)} x {df[3:]}.")
        else:
            out.append(pad + f"Logic op 0x{f.blend[1]:04X} on the bytes {_bytes(f.blend[2])}.")
    if f.written:
        out.append(pad + f"Written: the pixel is now {_bytes(f.result)}" +
                   (f" (colour mask {ch['mask']})" if not all(ch.get("mask", [1, 1, 1])[:3])
                    else "") + ".")
    elif t and any(v is False for v in t.values()):
        out.append(pad + f"Not written: the pixel stays {_bytes(f.result)}.")
    elif f.visible is None and t:
        out.append(pad + f"Not written (colour mask off): the pixel stays {_bytes(f.result)}.")
    return out


def _lighting(L, pad, kind):
    out = []
    pts = L["points"]
    if L["where"] == "fragment":
        out.append(pad + "Lit per fragment (GL_PHONG_WIN): eye position and normal interpolated "
                   "from the vertices (weights " + ", ".join(_f(w, 3) for w in L["weights"]) +
                   "), the normal renormalized, then the lighting equation:")
    elif len(pts) == 1 and kind == "point":
        out.append(pad + f"Lit at its vertex {pts[0]['_vertex']} (a point has its vertex's colour):")
    elif len(pts) == 1:
        out.append(pad + f"Lit at vertex {pts[0]['_vertex']}, the provoking vertex (flat "
                   f"shading: its colour is the whole {kind}'s):")
    else:
        out.append(pad + f"Lit at its {len(pts)} vertices; the fragment's colour is their colours "
                   "mixed with the perspective-correct weights " +
                   ", ".join(_f(w, 3) for w in L["weights"]) + ":")
    for p in pts:
        where = f"vertex {p['_vertex']}" if p["_vertex"] is not None else "the fragment"
        out.append(pad + f"  At {where}: eye position {_vec(p['eye'])}, normal {_vec(p['normal'])}")
        out.append(pad + f"    emission                         {_vec(p['emission'])}")
        out.append(pad + f"    global ambient x material ambient {_vec(p['global_ambient'])}")
        for lt in p["lights"]:
            out.extend(_light(lt, pad + "    "))
        s, c = p["sum"], p["clamped"]
        clipped = any(abs(a - b) > 1e-12 for a, b in zip(s, c))
        out.append(pad + f"    sum {_vec(s[:3])}" + (f" -> clamped to {_vec(c[:3])}" if clipped
                                                     else "") + f", alpha {s[3]:.3f} (the diffuse alpha)")
        if "primary" in p:
            out.append(pad + f"    GL_SEPARATE_SPECULAR_COLOR keeps the specular part apart: "
                       f"primary {_vec(p['primary'][:3])}, secondary {_vec(p['secondary'])} "
                       "(added after texturing)")
    return out


def _texture(T, pad):
    units = T["units"]
    out = []
    if units:
        out.append(pad + f"Textured: its colour before texturing "
                   f"{_vec(T['primary'])}, then unit by unit:")
    for u in units:
        st = ", ".join(_f(v, 4) for v in u["st"])
        c = u["coords"]
        head = (f"  unit {u['unit']} ({u['target']}, {u['base_format']}, wrap "
                f"{'/'.join(w[3:] for w in u['wrap'])}): coordinates (s, t, r, q) {_vec(c, 4)}"
                + (f" -> ({st}) after dividing by q" if c[3] != 1.0 else ""))
        out.append(pad + head)
        if u["lod"] is None:
            how = "no level of detail (one filter for both)"
        elif u["minified"]:
            how = f"level of detail {u['lod']:.3f}: minified"
        else:
            how = f"level of detail {u['lod']:.3f}: magnified"
        levels = u["levels"]
        if len(levels) == 2:
            (l0, w0, h0, a), (l1, w1, h1, b) = levels
            where = (f"levels {l0} ({w0}x{h0}) and {l1} ({w1}x{h1}) mixed {a:.3f} / {b:.3f}")
        else:
            lv, w, h, _ = levels[0]
            where = f"level {lv} ({w}x{h})"
        out.append(pad + f"    {how}; {u['filter']} in {where} gives the texel "
                   f"{_vec(u['texel'])} = {_bytes(round(v * 255) for v in u['texel'])}/255")
        env = u["env"] + (f" with GL_TEXTURE_ENV_COLOR {_vec(u['env_color'])}"
                          if "env_color" in u else "")
        out.append(pad + f"    {env}: {_vec(u['before'])} -> {_vec(u['after'])}")
    if "secondary" in T:
        out.append(pad + ("Then" if units else f"To its primary colour {_vec(T['primary'])}")
                   + f" the secondary (specular) colour {_vec(T['secondary'])} is added "
                   f"(GL_SEPARATE_SPECULAR_COLOR): {_vec(T['after'])}.")
    return out


def _light(lt, pad):
    n = lt["light"]
    out = []
    k = lt["attenuation"] * lt["spot"]
    if lt["distance"] is None:
        head = f"light {n} (directional): no attenuation"
    else:
        head = f"light {n} at distance {lt['distance']:.3f}: attenuation {lt['attenuation']:.3f}"
    if lt["_cos_spot"] is not None:
        cos = max(-1.0, min(1.0, lt["_cos_spot"]))
        angle = math.degrees(math.acos(cos))
        cutoff = math.degrees(math.acos(max(-1.0, min(1.0, lt["_cos_cutoff"]))))
        if lt["spot"] == 0.0 and cos <= lt["_cos_cutoff"]:
            head += (f"; spot: {angle:.1f} deg off the axis, outside the {cutoff:.1f} deg cutoff,"
                     " so this light does not reach the point")
        else:
            head += (f"; spot: {angle:.1f} deg off the axis (cutoff {cutoff:.1f} deg), factor "
                     f"cos^{lt['_spot_exponent']:g} = {lt['spot']:.3f}")
    out.append(pad + head)
    if k == 0.0:
        return out
    nl = lt["N_dot_L"]
    hkey = "R_dot_V" if "R_dot_V" in lt else "N_dot_H"
    hname = "R.V" if hkey == "R_dot_V" else "N.H"
    face = "faces the light" if nl > 0 else "faces away from the light: no diffuse, no highlight"
    out.append(pad + f"  N.L {nl:.3f} ({face}); {hname} {lt[hkey]:.3f}")
    out.append(pad + f"  ambient {_vec(lt['ambient'])}  diffuse {_vec(lt['diffuse'])}  "
               f"specular {_vec(lt['specular'])}")
    out.append(pad + f"  x {k:.3f} (attenuation x spot) = "
               f"{_vec(np.multiply(k, np.add(np.add(lt['ambient'], lt['diffuse']), lt['specular'])))}")
    return out
