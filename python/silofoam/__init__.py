# SPDX-License-Identifier: GPL-3.0-or-later
"""siloFoam post-processing and case tools (Debian's /usr/bin/python3 only).

Modules
-------
foamdict   read OpenFOAM dictionaries (siloDict, granularProperties, ...)
silodict   the siloDict schema and reader -> silogeometry.SiloGeometry
silomesh   mesh a case from system/siloDict (meshwriters writes the files)
presets    the numerics presets (etc/caseDicts/presets) a case includes
case       change a case's numerics: its preset or one entry
"""
