# Python tests: see below
