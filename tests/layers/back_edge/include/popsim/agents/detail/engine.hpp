// An internal header of the agents layer.
#pragma once
