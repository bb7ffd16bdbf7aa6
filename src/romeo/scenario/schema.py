"""Load and validate a scenario file (docs/scenarios.md). Every error names the file, the line and the field:
`pedestrian.yaml:12: criteria.min_clearance: must be a number >= 0, got 'abc'`. Unknown keys are errors.
$(find pkg) in world, actors and system_under_test is expanded by a resolver handed in (pkg -> path; the
runner passes rospkg's), so this module needs no ROS."""
import os
import re

import yaml

DEFAULT_WORLD = "$(find romeo)/maps/campus.bt"
CRITERIA = ("reach_goal", "no_collision", "min_clearance", "max_cross_track_error", "max_lateral_acceleration",
            "max_speed", "stay_inside")
TOP_KEYS = ("name", "world", "actors", "actor_states_rate", "vehicles", "system_under_test", "path", "goal",
            "time_limit", "seeds", "criteria", "expect")
# Hz of /actors/states in a scenario run: the runner records the actors' tracks for the report's pictures (the
# criteria use ground truth, clearance and collisions); every step (0) made the run some 15 % slower.
DEFAULT_ACTOR_STATES_RATE = 20.0
FIND = re.compile(r"\$\(find ([A-Za-z0-9_]+)\)")


class ScenarioError(ValueError):
    """A scenario file that cannot be run; str() lists every problem, one `file:line: field: what` a line."""

    def __init__(self, problems):
        super().__init__("\n".join(problems))
        self.problems = problems


class Vehicle:
    def __init__(self, robot_id, x, y, orientation_deg):
        self.robot_id, self.x, self.y, self.orientation_deg = robot_id, x, y, orientation_deg

    @property
    def ns(self):
        return "romeo%d" % self.robot_id


class Goal:
    """A circle (x, y, radius; m, map) or a polygon [(x, y), ...]."""

    def __init__(self, x=None, y=None, radius=None, polygon=None):
        self.x, self.y, self.radius, self.polygon = x, y, radius, polygon


class Scenario:
    """A validated scenario: every field as docs/scenarios.md has it, defaults filled in."""

    def __init__(self, **fields):
        self.__dict__.update(fields)


def _got(node):
    return repr(node.value) if isinstance(node, yaml.ScalarNode) else "a " + {
        yaml.MappingNode: "mapping", yaml.SequenceNode: "list"}[type(node)]


class _Checker:
    def __init__(self, path, resolver):
        self.path, self.resolver, self.problems = path, resolver, []
        self._constructor = yaml.SafeLoader("")

    def error(self, node, field, what):
        self.problems.append("%s:%d: %s: %s" % (self.path, node.start_mark.line + 1, field, what))

    def value(self, node):
        return self._constructor.construct_object(node, deep=True)

    def mapping(self, node, field, keys, required=()):
        """{key: node} of a mapping node with only `keys`, or None (an error said why)."""
        if not isinstance(node, yaml.MappingNode):
            self.error(node, field, "must be a mapping, got %s" % _got(node))
            return None
        out = {}
        for k, v in node.value:
            name = self.value(k) if isinstance(k, yaml.ScalarNode) else None
            sub = "%s.%s" % (field, name) if field else str(name)
            if name not in keys:
                self.error(k, sub, "unknown key (known: %s)" % ", ".join(keys))
            elif name in out:
                self.error(k, sub, "given twice")
            else:
                out[name] = v
        for k in required:
            if k not in out:
                self.error(node, "%s.%s" % (field, k) if field else k, "missing")
        return out

    def number(self, node, field, minimum=None, strict=False):
        v = self.value(node) if isinstance(node, yaml.ScalarNode) else None
        ok = isinstance(v, (int, float)) and not isinstance(v, bool) and v == v
        if ok and minimum is not None:
            ok = v > minimum if strict else v >= minimum
        if not ok:
            bound = "" if minimum is None else (" > %g" if strict else " >= %g") % minimum
            self.error(node, field, "must be a number%s, got %s" % (bound, _got(node)))
            return None
        return float(v)

    def integer(self, node, field, minimum=0):
        v = self.value(node) if isinstance(node, yaml.ScalarNode) else None
        if not isinstance(v, int) or isinstance(v, bool) or v < minimum:
            self.error(node, field, "must be an integer >= %d, got %s" % (minimum, _got(node)))
            return None
        return v

    def boolean(self, node, field):
        v = self.value(node) if isinstance(node, yaml.ScalarNode) else None
        if not isinstance(v, bool):
            self.error(node, field, "must be true or false, got %s" % _got(node))
            return None
        return v

    def text(self, node, field, pattern=None, expand=False, is_file=False):
        v = self.value(node) if isinstance(node, yaml.ScalarNode) else None
        if isinstance(v, (int, float)) and not isinstance(v, bool) and not pattern and not expand:
            v = str(v)
        if not isinstance(v, str) or v == "" or (pattern and not re.fullmatch(pattern, v)):
            what = "letters, digits and _" if pattern else "a string"
            self.error(node, field, "must be %s, got %s" % (what, _got(node)))
            return None
        v = self.expand(node, field, v) if expand else v
        if is_file and v is not None and not os.path.isfile(v):
            self.error(node, field, "no such file: %s" % v)
        return v

    def scalar_text(self, node, field):
        """A roslaunch argument: any scalar, as roslaunch reads it (true -> "true")."""
        if not isinstance(node, yaml.ScalarNode) or node.value == "":
            self.error(node, field, "must be a string, number or boolean, got %s" % _got(node))
            return None
        return self.expand(node, field, node.value)

    def expand(self, node, field, v):
        for pkg in FIND.findall(v):
            try:
                where = self.resolver(pkg) if self.resolver else None
            except Exception as e:  # the resolver's own error (rospkg's ResourceNotFound) names the package
                self.error(node, field, "$(find %s): %s" % (pkg, e or "package not found"))
                return None
            if where is not None:
                v = v.replace("$(find %s)" % pkg, where)
        return v

    def points(self, node, field, least):
        """[(x, y), ...] of a list of at least `least` [x, y] pairs."""
        if not isinstance(node, yaml.SequenceNode) or len(node.value) < least:
            self.error(node, field, "must be a list of at least %d [x, y] points, got %s" % (least, _got(node)))
            return None
        out = []
        for i, p in enumerate(node.value):
            sub = "%s[%d]" % (field, i)
            if not isinstance(p, yaml.SequenceNode) or len(p.value) != 2:
                self.error(p, sub, "must be a point [x, y], got %s" % _got(p))
                out = None
                continue
            xy = [self.number(c, sub) for c in p.value]
            if out is not None and None not in xy:
                out.append(tuple(xy))
            else:
                out = None
        return out


def _vehicles(c, node):
    if not isinstance(node, yaml.SequenceNode) or not node.value:
        c.error(node, "vehicles", "must be a non-empty list, got %s" % _got(node))
        return []
    out, ids = [], set()
    for i, v in enumerate(node.value):
        field = "vehicles[%d]" % i
        m = c.mapping(v, field, ("robot_id", "x", "y", "orientation_deg"), required=("robot_id",))
        if m is None:
            continue
        rid = c.integer(m["robot_id"], field + ".robot_id") if "robot_id" in m else None
        if rid is not None and rid in ids:
            c.error(m["robot_id"], field + ".robot_id", "robot_id %d is given twice" % rid)
        ids.add(rid)
        pose = [c.number(m[k], field + "." + k) if k in m else 0.0 for k in ("x", "y", "orientation_deg")]
        out.append(Vehicle(rid, *pose))
    return out


def _goal(c, node):
    m = c.mapping(node, "goal", ("x", "y", "radius", "polygon"))
    if m is None:
        return None
    if "polygon" in m:
        for k in ("x", "y", "radius"):
            if k in m:
                c.error(m[k], "goal." + k, "a goal is a circle (x, y, radius) or a polygon, not both")
        return Goal(polygon=c.points(m["polygon"], "goal.polygon", 3))
    for k in ("x", "y", "radius"):
        if k not in m:
            c.error(node, "goal." + k, "missing (a goal is {x, y, radius} or {polygon: [[x, y], ...]})")
    return Goal(x=c.number(m["x"], "goal.x") if "x" in m else None,
                y=c.number(m["y"], "goal.y") if "y" in m else None,
                radius=c.number(m["radius"], "goal.radius", 0, strict=True) if "radius" in m else None)


def _seeds(c, node):
    if isinstance(node, yaml.SequenceNode):
        if not node.value:
            c.error(node, "seeds", "must be a count >= 1 or a non-empty list of seeds, got an empty list")
        seeds = [c.integer(s, "seeds[%d]" % i) for i, s in enumerate(node.value)]
        for i, s in enumerate(seeds):
            if s is not None and s in seeds[:i]:
                c.error(node.value[i], "seeds[%d]" % i, "seed %d is given twice" % s)
        return seeds
    n = c.integer(node, "seeds", minimum=1)
    return list(range(n)) if n else []


def _criteria(c, node, has):
    m = c.mapping(node, "criteria", CRITERIA)
    if m is None:
        return {}
    if not m:
        c.error(node, "criteria", "must name at least one criterion (%s)" % ", ".join(CRITERIA))
    out = {}
    for k, v in m.items():
        field = "criteria." + k
        if k == "no_collision":
            out[k] = c.boolean(v, field)
        elif k == "stay_inside":
            out[k] = c.points(v, field, 3)
        else:
            out[k] = c.number(v, field, 0, strict=k == "reach_goal")
        need = {"reach_goal": "goal", "max_cross_track_error": "path"}.get(k)
        if need and need not in has:
            c.error(v, field, "needs a %s in the scenario" % need)
    return out


def _expect(c, node, criteria):
    if isinstance(node, yaml.ScalarNode) and node.value == "pass":
        return []
    if not isinstance(node, yaml.SequenceNode):
        c.error(node, "expect", "must be pass or a list of the criteria expected to fail, got %s" % _got(node))
        return None
    out = []
    for i, n in enumerate(node.value):
        v = c.value(n) if isinstance(n, yaml.ScalarNode) else None
        if v not in criteria:
            c.error(n, "expect[%d]" % i, "must be one of this scenario's criteria (%s), got %s"
                    % (", ".join(criteria) or "none", _got(n)))
        else:
            out.append(v)
    return out


def load(path, resolver=None):
    """The Scenario of the file at `path`; raises ScenarioError (every problem, each with file, line,
    field). resolver(pkg) -> the package's path, for $(find pkg) (None: left as written). The files it
    names (world, actors, system_under_test.launch) must exist."""
    with open(path) as f:
        text = f.read()
    return parse(text, path, resolver, check_files=True)


def parse(text, path="<string>", resolver=None, check_files=False):
    """load() of the text of a file named `path` (in the messages); check_files: whether the files it
    names must exist."""
    try:
        root = yaml.compose(text, Loader=yaml.SafeLoader)
    except yaml.YAMLError as e:
        mark = getattr(e, "problem_mark", None)
        raise ScenarioError(["%s:%d: %s" % (path, mark.line + 1 if mark else 0, str(e).replace("\n", " "))])
    if root is None:
        raise ScenarioError(["%s:1: the file is empty" % path])
    c = _Checker(path, resolver)
    m = c.mapping(root, "", TOP_KEYS, required=("name", "vehicles", "system_under_test", "time_limit", "seeds",
                                                  "criteria"))
    if m is None:
        raise ScenarioError(c.problems)
    s = Scenario(source=path, world=c.expand(root, "world", DEFAULT_WORLD), actors="none",
                 actor_states_rate=DEFAULT_ACTOR_STATES_RATE, path=None, goal=None,
                 expect=None, vehicles=[], criteria={}, seeds=[], sut_launch=None, sut_args={})
    if "name" in m:
        s.name = c.text(m["name"], "name", pattern=r"[A-Za-z0-9_]+")
    if "world" in m:
        s.world = c.text(m["world"], "world", expand=True, is_file=check_files)
    if "actors" in m:
        s.actors = c.text(m["actors"], "actors", expand=True, is_file=check_files and m["actors"].value != "none")
    if "actor_states_rate" in m:
        rate = c.number(m["actor_states_rate"], "actor_states_rate", 0)
        if rate is not None and rate > 1000.0:
            c.error(m["actor_states_rate"], "actor_states_rate", "must be at most 1000 Hz, got %g" % rate)
        s.actor_states_rate = rate
    if "vehicles" in m:
        s.vehicles = _vehicles(c, m["vehicles"])
    if "system_under_test" in m:
        sut = c.mapping(m["system_under_test"], "system_under_test", ("launch", "args"), required=("launch",))
        if sut and "launch" in sut:
            s.sut_launch = c.text(sut["launch"], "system_under_test.launch", expand=True, is_file=check_files)
        if sut and "args" in sut:
            args = sut["args"]
            if not isinstance(args, yaml.MappingNode):
                c.error(args, "system_under_test.args", "must be a mapping, got %s" % _got(args))
            else:
                for k, v in args.value:
                    key = c.text(k, "system_under_test.args", pattern=r"[A-Za-z0-9_]+")
                    s.sut_args[key] = c.scalar_text(v, "system_under_test.args.%s" % key)
    if "path" in m:
        s.path = c.points(m["path"], "path", 2)
    if "goal" in m:
        s.goal = _goal(c, m["goal"])
    if "time_limit" in m:
        s.time_limit = c.number(m["time_limit"], "time_limit", 0, strict=True)
    if "seeds" in m:
        s.seeds = _seeds(c, m["seeds"])
    if "criteria" in m:
        s.criteria = _criteria(c, m["criteria"], set(k for k in ("goal", "path") if k in m))
        limit = s.criteria.get("reach_goal")
        if limit and getattr(s, "time_limit", None) and limit > s.time_limit:
            node = next(v for k, v in m["criteria"].value if k.value == "reach_goal")
            c.error(node, "criteria.reach_goal", "%g s is beyond time_limit %g s" % (limit, s.time_limit))
    if "expect" in m:
        s.expect = _expect(c, m["expect"], list(s.criteria))
    if c.problems:
        raise ScenarioError(c.problems)
    return s
