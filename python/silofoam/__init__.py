# SPDX-License-Identifier: GPL-3.0-or-later
"""siloFoam post-processing and case tools (Debian's /usr/bin/python3 only).

Modules
-------
foamdict   read OpenFOAM dictionaries (siloDict, granularProperties, ...)
silomesh   silo geometry from system/siloDict -> blockMeshDict, setFieldsDict
"""
