"""Interpolation of scattered data (reference section 2): plain numpy arrays in and out.

Polynomial collocation and least squares (eqs. 2-9), cubic splines (2.3), radial basis
functions and Kansa's method (2.4, eqs. 10-18), moving least squares and Shepard (2.5,
eqs. 19-32, 57); `sample` applies them to particle fields (gauges, ``parsph probe``).
"""
from .mls import MLS, Shepard
from .particles import METHODS, sample
from .polynomial import PolynomialFit, best_straight_line
from .rbf import RBF, KansaLaplace, WendlandRBF, wendland
from .splines import CubicSpline1D

__all__ = ["MLS", "Shepard", "PolynomialFit", "best_straight_line", "RBF", "KansaLaplace",
           "WendlandRBF", "wendland", "CubicSpline1D", "METHODS", "sample"]
