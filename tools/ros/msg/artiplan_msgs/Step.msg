# One executed step of the plan and what the camera showed after it.
uint32 step
uint32 plan
string action
int32[] expected_steps
int32[] perceived_steps
bool agrees
bool replanned
