#[denavit::robot(
    revolute(q1, 0, 100mm, 0),
    revolute(q2, 0, 100mm, 0),
    revolute(q3, 0, 100mm, 0),
    revolute(q4, 0, 100mm, 0),
    revolute(q5, 0, 100mm, 0),
    revolute(q6, 0, 100mm, 0),
    revolute(q7, 0, 100mm, 0),
    revolute(q8, 0, 100mm, 0),
    revolute(q9, 0, 100mm, 0),
    revolute(q10, 0, 100mm, 0),
    revolute(q11, 0, 100mm, 0),
    revolute(q12, 0, 100mm, 0),
    revolute(q13, 0, 100mm, 0),
    revolute(q14, 0, 100mm, 0),
    revolute(q15, 0, 100mm, 0),
    revolute(q16, 0, 100mm, 0),
    revolute(q17, 0, 100mm, 0),
)]
struct Snake;

fn main() {}
