"""HarmonicTransfer VTK filters (cuboid maps by harmonic 1-forms)."""
from .HarmonicTransferFilters import *  # noqa: F401,F403
