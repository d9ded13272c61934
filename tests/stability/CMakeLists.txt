# Tests of sim/stability/.
