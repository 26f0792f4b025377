"""Unit conversions used across exurotor (SI inside; rpm and Hz only at the edges).

Speeds are rad/s inside every function; rpm and Hz appear in plots, the command line and reports.
Convert with these names instead of writing ``math.pi / 30`` or ``2 * math.pi`` again::

    >>> from exurotor.units import RPM, RpmToRadPerS, RadPerSToHz
    >>> round(RpmToRadPerS(3000.0), 6), round(3000.0 * RPM, 6)
    (314.159265, 314.159265)
    >>> round(RadPerSToHz(RpmToRadPerS(3000.0)), 9)
    50.0
"""

import math

__all__ = ["TWO_PI", "RPM", "HZ", "RpmToRadPerS", "RadPerSToRpm", "HzToRadPerS", "RadPerSToHz",
           "RpmToHz", "HzToRpm"]

TWO_PI = 2.0 * math.pi
RPM = TWO_PI / 60.0   # rad/s per rpm
HZ = TWO_PI           # rad/s per Hz


def RpmToRadPerS(rpm):
    """Speed in rpm -> rad/s (works on floats and numpy arrays)."""
    return rpm * RPM


def RadPerSToRpm(speed):
    """Speed in rad/s -> rpm (works on floats and numpy arrays)."""
    return speed / RPM


def HzToRadPerS(hz):
    """Frequency in Hz -> rad/s (works on floats and numpy arrays)."""
    return hz * HZ


def RadPerSToHz(omega):
    """Angular frequency in rad/s -> Hz (works on floats and numpy arrays)."""
    return omega / HZ


def RpmToHz(rpm):
    """Speed in rpm -> rotation frequency in Hz."""
    return rpm / 60.0


def HzToRpm(hz):
    """Rotation frequency in Hz -> speed in rpm."""
    return hz * 60.0
