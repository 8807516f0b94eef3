/*---------------------------------------------------------------------------*\
  siloFoam: granular flow out of silos with OpenFOAM
-------------------------------------------------------------------------------
    Copyright (C) 2026 siloFoam developers
-------------------------------------------------------------------------------
License
    This file is part of siloFoam, which is free software: you can
    redistribute it and/or modify it under the terms of the GNU General
    Public License as published by the Free Software Foundation, either
    version 3 of the License, or (at your option) any later version.
    siloFoam is distributed WITHOUT ANY WARRANTY; see the file LICENSE.
-------------------------------------------------------------------------------
Namespace
    Foam::stopSignals

Description
    SIGTERM (schedulers, kill) and SIGINT (Ctrl-C) ask granularInterFoam to
    finish the current time step, write it and stop with exit code 0, so a
    restart continues exactly where the run stopped.  A second signal of
    the same kind while the first is being handled aborts as usual.

    The request is reduced over all processors every step, so a parallel
    run stops on the same step everywhere.

\*---------------------------------------------------------------------------*/

#ifndef stopSignals_H
#define stopSignals_H

#include <csignal>
#include "Pstream.H"

namespace Foam
{
namespace stopSignals
{

//- The signal received, 0 if none
inline volatile std::sig_atomic_t& received()
{
    static volatile std::sig_atomic_t sig = 0;
    return sig;
}

extern "C" inline void handler(int sig)
{
    received() = sig;
    // a second signal of this kind gets the default action (abort)
    std::signal(sig, SIG_DFL);
}

//- Install the handler for SIGTERM and SIGINT
inline void install()
{
    std::signal(SIGTERM, handler);
    std::signal(SIGINT, handler);
}

//- True on every processor if any processor received a signal
inline bool requested()
{
    return returnReduce(received() != 0, orOp<bool>());
}

} // End namespace stopSignals
} // End namespace Foam

#endif

// ************************************************************************* //
