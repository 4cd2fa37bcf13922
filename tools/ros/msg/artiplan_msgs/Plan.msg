# A plan the node made: the first (replan 0) or one per replan.
uint32 replan
int32[] from_steps
string[] actions
string engine
uint32 optimal_length
