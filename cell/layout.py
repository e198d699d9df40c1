"""The cell layout as immutable data: where the robot, brush, canvas, cups and sponge are.

All lengths in metres, angles in radians, poses as 4x4 homogeneous transforms in the robot
base frame unless a name says otherwise (monogram notation: `X_BC` is the canvas frame C in
the robot base B). The cell file (TOML, mm and degrees) is read by `cell.cellfile`.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from cell.arm import ArmModel


@dataclass(frozen=True)
class BrushSpec:
    """The brush held by the tool, and the parameters of its mark model (`cell.brush`)."""

    kind: str  # "flat" or "round"
    width: float  # bristle width across the flat face (round: diameter), m
    thickness: float  # bristle thickness (flat brush edge-on mark width), m
    length: float  # free bristle length, m
    press_full: float  # press depth at which the mark reaches the full width, m
    press_max: float  # deepest press the planner may use, m
    paint_per_dip: float  # paint budget per dip as painted area (length x width), m^2


@dataclass(frozen=True)
class ToolSpec:
    """Brush + fixture on the flange. `X_FT`: brush TCP (bristle tip) in the flange frame.

    Along tool z from the flange face: the adapter bolted to the flange (a cylinder; length
    0 = none), the holder (fixture + handle, a cylinder), then the bristles."""

    name: str
    X_FT: np.ndarray  # 4x4; tool z points out of the brush
    mass: float  # kg, > 0
    cog: np.ndarray  # (3,) centre of gravity in the flange frame, m
    holder_diameter: float  # m
    holder_length: float  # from the adapter (or the flange) to where the bristles start, m
    brush: BrushSpec
    adapter_diameter: float = 0.0  # m
    adapter_length: float = 0.0  # m, from the flange face


@dataclass(frozen=True)
class CanvasSpec:
    """The painting surface. Its frame C (origin at a corner, x along width, y along height,
    z out of the surface) is the RAPID work object; `X_BC` puts C on the painting surface."""

    width: float  # along canvas x, m
    height: float  # along canvas y, m
    thickness: float  # board thickness below the surface, m
    X_BC: np.ndarray  # 4x4


@dataclass(frozen=True)
class CupSpec:
    """An open cylindrical cup standing on the table: paint (with a grey) or water."""

    name: str
    kind: str  # "paint" or "water"
    grey: float | None  # paint grey, 0 = black .. 1 = white; None for water
    p_BO: np.ndarray  # (3,) centre of the cup's bottom (on the table), m
    diameter: float  # inner diameter, m
    depth: float  # inner depth, m
    wall: float  # wall thickness, m
    level: float  # paint or water level above the inner bottom, m


@dataclass(frozen=True)
class SpongeSpec:
    """The drying sponge: a box standing on the table."""

    p_BO: np.ndarray  # (3,) centre of its bottom face, m
    size: np.ndarray  # (3,) x, y, z extent, m


@dataclass(frozen=True)
class ObstacleSpec:
    """Extra geometry: a box, a cylinder (axis along its z) or a mesh file (trimesh)."""

    name: str
    shape: str  # "box", "cylinder" or "mesh"
    X_BO: np.ndarray  # 4x4 pose of the obstacle's frame
    size: np.ndarray | None = None  # box: (3,) extents, m
    radius: float | None = None  # cylinder
    length: float | None = None  # cylinder
    mesh_path: str | None = None  # mesh (absolute path, resolved against the cell file)
    mesh_scale: float = 1.0  # mesh units to metres (0.001 for a mesh in mm)


@dataclass(frozen=True)
class TableSpec:
    """The table the robot and everything else stand on: its top is at z = top_z."""

    top_z: float
    size: np.ndarray  # (3,) extents; the table is centred at `center_xy` under its top
    center_xy: np.ndarray  # (2,)


@dataclass(frozen=True)
class MotionSpec:
    """Safe heights and speeds (heights above the canvas surface or a cup's rim)."""

    approach_height: float  # brush tip above the surface before touch-down, m
    travel_height: float  # brush tip above the canvas surface for pen-up travel, m
    cup_clearance: float  # brush tip above a cup rim when moving over it, m
    paint_speed: float  # brush tip speed while painting, m/s
    approach_speed: float  # touch-down / lift-off speed, m/s
    travel_speed: float  # TCP speed cap for transfers, m/s
    touchdown_length: float  # length of the touch-down and lift-off ramps along the stroke, m
    #: the last stretch of an approach (and the first of a lift) above the canvas that runs at
    #: approach_speed; above it the brush moves at travel_speed. None: all of it, m
    slow_height: float | None = None


@dataclass(frozen=True)
class Cell:
    """Everything the planner needs to know about the work cell."""

    name: str
    arm: ArmModel
    X_WB: np.ndarray  # 4x4 robot base in the world (RAPID world = base in the default cell)
    table: TableSpec
    tool: ToolSpec
    canvas: CanvasSpec
    cups: tuple[CupSpec, ...]
    sponge: SpongeSpec
    motion: MotionSpec
    obstacles: tuple[ObstacleSpec, ...] = field(default_factory=tuple)
    source: str = "<default>"  # the cell file this came from

    @property
    def paint_cups(self) -> tuple[CupSpec, ...]:
        return tuple(c for c in self.cups if c.kind == "paint")

    @property
    def water_cup(self) -> CupSpec:
        return next(c for c in self.cups if c.kind == "water")

    @property
    def greys(self) -> np.ndarray:
        """The paint greys available, in cup order."""
        return np.array([c.grey for c in self.paint_cups], dtype=float)

    def cup(self, name: str) -> CupSpec:
        """The cup called `name` (KeyError naming the cups there are, if none)."""
        for c in self.cups:
            if c.name == name:
                return c
        raise KeyError(f"no cup {name!r} in cell {self.name!r}: the cups are "
                       f"{', '.join(c.name for c in self.cups)}")

    def cup_for_grey(self, grey: float) -> CupSpec:
        """The paint cup whose grey is nearest to `grey`."""
        cups = self.paint_cups
        return cups[int(np.argmin([abs(c.grey - grey) for c in cups]))]
