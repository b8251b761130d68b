// Everything of hvsa's public API.
#pragma once
#include "hvsa/approximate.h"
#include "hvsa/distance.h"
#include "hvsa/errors.h"
#include "hvsa/io.h"
#include "hvsa/mesh.h"
#include "hvsa/projection.h"
#include "hvsa/proxy.h"
#include "hvsa/remesh.h"
