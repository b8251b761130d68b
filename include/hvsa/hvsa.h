// Everything of hvsa's public API.
#pragma once
#include "hvsa/approximate.h"
#include "hvsa/distance.h"
#include "hvsa/errors.h"
#include "hvsa/face_data.h"
#include "hvsa/fit.h"
#include "hvsa/io.h"
#include "hvsa/mesh.h"
#include "hvsa/metric.h"
#include "hvsa/proxy.h"
