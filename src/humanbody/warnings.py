"""Warnings issued by humanbody."""

from __future__ import annotations


class HumanbodyWarning(UserWarning):
    """Base class of humanbody's warnings."""


class OutsidePopulationWarning(HumanbodyWarning):
    """A subject lies outside the population an anthropometric table was measured on."""


class UnusualMeasurementWarning(HumanbodyWarning):
    """A measurement is possible but far from what the anthropometric table estimates."""


class InputColumnsWarning(HumanbodyWarning):
    """An input file's columns or header were read with an assumption: ignored columns, or a
    unit the file does not state."""


class TrimmedFramesWarning(HumanbodyWarning):
    """Frames of a recording were left out: the leading and trailing frames in which a marker
    that the fit uses is missing."""


class LabAxesWarning(HumanbodyWarning):
    """The data do not look like our z-up world's: a fitted pelvis far from upright, as a
    y-up lab read without ``--lab-axes`` gives."""


class MarkerZerosWarning(HumanbodyWarning):
    """Marker samples at exactly (0, 0, 0) were read as missing: how motion-capture exports
    write a marker they did not track, not a position."""


class ExportWarning(HumanbodyWarning):
    """An exported model lacks something humanbody could not find in its URDF (springs,
    muscles of a URDF without a ``<humanbody>`` element)."""


class ExternalLoadsWarning(HumanbodyWarning):
    """External loads were read with an assumption or in part: loads left out (disabled, or on
    bodies the model lacks), or the angles filtered at the loads file's cutoff."""


class CalibrationWarning(HumanbodyWarning):
    """A static trial's calibration assumed something: a length kept from the table (its
    landmarks missing), the height estimated, an axis or angle the landmarks leave free."""
