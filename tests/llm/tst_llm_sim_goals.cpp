// The simulated LLM's goal language (llm/sim_goal_reader.h, docs/llm-simulator.md "The goal
// language"). Sets of phrasings an operator might type on the paper's three scenes, none of
// them a scene's own phrasing, each with the goal it means: the author's sixty, a held-out
// sixty written by another hand before reading the reader, and four fresh sets of thirty
// written one after another, the last untouched by any change ("How well it reads"). Each
// set's share read correctly is printed and must be at least 90 %, a reading that differs
// from the goal meant fails outright (a wrong goal planned is worse than a refusal), and a
// refusal must name words of the goal. Goals it must not read fail with llm.not-understood
// and a one-line message naming the part it could not read and goals it does read. Typos
// are read through only without doubt. Positions follow the sections' real coordinates; a
// refusal draws no random number. Through the pipeline: a free-form goal reaches a plan,
// and an unreadable one ends formulate at once, not re-asked and not llm.stuck.

#include <QtTest>

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <fstream>
#include <map>
#include <string>
#include <vector>

#include "llm/chat.h"
#include "llm/sim_goal_lexicon.h"
#include "llm/sim_goal_reader.h"
#include "llm/sim_goal_typos.h"
#include "llm/simulated_backend.h"
#include "llm/simulation_context.h"
#include "pipeline/pipeline.h"
#include "support/pipeline_test_helpers.h"
#include "world/goal.h"
#include "world/scenario.h"
#include "world/scene_file.h"

using namespace nesy;

namespace {

struct Phrasing {
  const char* scene;
  const char* text;
  std::vector<std::pair<const char*, const char*>> goal;  // block, what it stands on
};

// Written for these scenes, as operators type: capitals, commas, "please", put/place/move/
// drop, "on top of", "onto", position words, distances, orders, the alphabet.
//   pickplace: red t4, green t5, blue t6 (the front row, left to right), the basket right of t6
//   stack:     green on t2 (back centre), red on green, blue on red
//   rearrange: blue t4, red t5, green t6; Y on blue, Z on red, X on green
const std::vector<Phrasing>& phrasings() {
  static const std::vector<Phrasing> all = {
      // ---- pick-and-place: one block into the basket
      {"pickplace", "Put the green block in the basket.", {{"green", "basket"}}},
      {"pickplace", "please place red into the basket", {{"red", "basket"}}},
      {"pickplace", "Drop blue in the basket", {{"blue", "basket"}}},
      {"pickplace", "move the green one into the basket, please", {{"green", "basket"}}},
      {"pickplace", "put the block nearest to the basket into it", {{"blue", "basket"}}},
      {"pickplace", "Move the block that is farthest from the basket into the basket", {{"red", "basket"}}},
      {"pickplace", "pick up the green block and put it in the basket", {{"green", "basket"}}},
      {"pickplace", "GREEN IN THE BASKET", {{"green", "basket"}}},
      {"pickplace", "red into basket", {{"red", "basket"}}},
      {"pickplace", "Could you put the blue cube in the basket?", {{"blue", "basket"}}},
      {"pickplace", "place the block on the front left section in the basket", {{"red", "basket"}}},
      {"pickplace", "put the middle block in the basket", {{"green", "basket"}}},
      {"pickplace", "move the leftmost block into the basket", {{"red", "basket"}}},
      {"pickplace", "Put the block on t6 into the basket", {{"blue", "basket"}}},
      {"pickplace", "throw the closest block to the basket in it", {{"blue", "basket"}}},
      {"pickplace", "Can you drop the red one in the basket for me?", {{"red", "basket"}}},
      {"pickplace", "I'd like the blue cube to go in the basket", {{"blue", "basket"}}},
      {"pickplace", "move the block furthest from the basket over to the basket", {{"red", "basket"}}},
      {"pickplace", "drop the green block into the bin", {{"green", "basket"}}},
      {"pickplace", "Take the block on the right and place it in the basket", {{"blue", "basket"}}},
      // ---- stack: one tower, bottom to top
      {"stack",
       "Stack red on the bottom, then green, then blue on top, on t3",
       {{"red", "t3"}, {"green", "red"}, {"blue", "green"}}},
      {"stack",
       "please build a tower on the left side with blue at the bottom, red in the middle and green on top",
       {{"blue", "t4"}, {"red", "blue"}, {"green", "red"}}},
      {"stack",
       "From bottom to top: green, blue, red, on section 5",
       {{"green", "t5"}, {"blue", "green"}, {"red", "blue"}}},
      {"stack", "put red on top of blue on top of green on t1", {{"green", "t1"}, {"blue", "green"}, {"red", "blue"}}},
      {"stack",
       "stack the blocks on the front left section: blue, green, red from bottom to top",
       {{"blue", "t4"}, {"green", "blue"}, {"red", "green"}}},
      {"stack",
       "Make a tower in the back right corner, red at the bottom, blue in the middle, green at the top",
       {{"red", "t3"}, {"blue", "red"}, {"green", "blue"}}},
      {"stack", "stack green on blue", {{"green", "blue"}}},
      {"stack", "please flip the tower upside down", {{"blue", "t2"}, {"red", "blue"}, {"green", "red"}}},
      {"stack",
       "Build a stack on the right: green at the bottom, red in the middle, blue on top.",
       {{"green", "t6"}, {"red", "green"}, {"blue", "red"}}},
      {"stack",
       "blue on green on red, on the front centre section",
       {{"red", "t5"}, {"green", "red"}, {"blue", "green"}}},
      {"stack",
       "Stack them from top to bottom as blue, red, green on t4",
       {{"green", "t4"}, {"red", "green"}, {"blue", "red"}}},
      {"stack",
       "put the red block onto t6, the green block onto the red block and the blue block onto the green block",
       {{"red", "t6"}, {"green", "red"}, {"blue", "green"}}},
      {"stack",
       "I'd like a tower at the back left: green, red, blue from the bottom up",
       {{"green", "t1"}, {"red", "green"}, {"blue", "red"}}},
      {"stack",
       "stack red at the bottom, blue in the middle, green on top, in the middle of the front row",
       {{"red", "t5"}, {"blue", "red"}, {"green", "blue"}}},
      {"stack",
       "stack the blocks in the order blue, green, red on the back right section",
       {{"blue", "t3"}, {"green", "blue"}, {"red", "green"}}},
      {"stack",
       "Stack all three blocks on t6 with blue at the bottom and red on top",
       {{"blue", "t6"}, {"green", "blue"}, {"red", "green"}}},
      {"stack",
       "put the blocks in one stack on t4, green at the bottom and blue at the top",
       {{"green", "t4"}, {"red", "green"}, {"blue", "red"}}},
      {"stack",
       "Place green on top of red and blue on top of green, on section 4",
       {{"red", "t4"}, {"green", "red"}, {"blue", "green"}}},
      {"stack", "reverse the order of the stack", {{"blue", "t2"}, {"red", "blue"}, {"green", "red"}}},
      {"stack",
       "STACK RED, GREEN AND BLUE ON T5, RED AT THE BOTTOM",
       {{"red", "t5"}, {"green", "red"}, {"blue", "green"}}},
      // ---- rearrange: letter blocks onto colour blocks or sections
      {"rearrange",
       "Put X on the blue block, Z on the red block and Y on the green block",
       {{"x", "blue"}, {"z", "red"}, {"y", "green"}}},
      {"rearrange",
       "please arrange the letters in alphabetical order from left to right",
       {{"x", "blue"}, {"y", "red"}, {"z", "green"}}},
      {"rearrange", "X on red, Y on green, Z on blue", {{"x", "red"}, {"y", "green"}, {"z", "blue"}}},
      {"rearrange", "Swap X and Y", {{"x", "blue"}, {"y", "green"}}},
      {"rearrange",
       "put the letter blocks in reverse alphabetical order, left to right",
       {{"z", "blue"}, {"y", "red"}, {"x", "green"}}},
      {"rearrange", "Move block Z onto the green block and block X onto the red block", {{"z", "green"}, {"x", "red"}}},
      {"rearrange", "move Y to the back left", {{"y", "t1"}}},
      {"rearrange",
       "put X on the back centre section, Y on blue and Z on green",
       {{"x", "t2"}, {"y", "blue"}, {"z", "green"}}},
      {"rearrange",
       "sort the letter blocks alphabetically from right to left",
       {{"z", "blue"}, {"y", "red"}, {"x", "green"}}},
      {"rearrange", "from left to right: Y, Z, X", {{"y", "blue"}, {"z", "red"}, {"x", "green"}}},
      {"rearrange",
       "Put Z on top of the blue block, X on top of the red one and Y on top of the green one",
       {{"z", "blue"}, {"x", "red"}, {"y", "green"}}},
      {"rearrange", "X goes on blue, Y goes on red, Z goes on green", {{"x", "blue"}, {"y", "red"}, {"z", "green"}}},
      {"rearrange",
       "Arrange X, Y and Z alphabetically from left to right.",
       {{"x", "blue"}, {"y", "red"}, {"z", "green"}}},
      {"rearrange", "Put Y onto the back right section", {{"y", "t3"}}},
      {"rearrange", "Could you swap the X and Z blocks?", {{"x", "red"}, {"z", "green"}}},
      {"rearrange", "Z on blue, Y on red, X on green please", {{"z", "blue"}, {"y", "red"}, {"x", "green"}}},
      {"rearrange", "put x on green, y on blue, z on red", {{"x", "green"}, {"y", "blue"}, {"z", "red"}}},
      {"rearrange", "put the letters in alphabetical order", {{"x", "blue"}, {"y", "red"}, {"z", "green"}}},
      {"rearrange", "Y on the red block and X on the blue block", {{"y", "red"}, {"x", "blue"}}},
      {"rearrange", "Put X, Y, Z on blue, red and green respectively", {{"x", "blue"}, {"y", "red"}, {"z", "green"}}},
  };
  return all;
}

// Held out: written by another hand before its author read the reader or its tests, and
// measured before the reader was changed for them: 46/60, one read wrong (docs/llm-simulator.md,
// "How well it reads"). Terse, chatty, typos, "bin"/"container", ordinals, orders.
const std::vector<Phrasing>& held_out_phrasings() {
  static const std::vector<Phrasing> all = {
      // ---- pick-and-place
      {"pickplace", "red in basket", {{"red", "basket"}}},
      {"pickplace", "could you please put the red one into the basket for me", {{"red", "basket"}}},
      {"pickplace", "Drop the green cube in the bin.", {{"green", "basket"}}},
      {"pickplace", "place blue block into container", {{"blue", "basket"}}},
      {"pickplace", "pls move the gren block to the basket thanks", {{"green", "basket"}}},
      {"pickplace", "Put the leftmost block in the basket", {{"red", "basket"}}},
      {"pickplace", "move the middle cube into the basket", {{"green", "basket"}}},
      {"pickplace", "transfer the block nearest to the basket into the basket", {{"blue", "basket"}}},
      {"pickplace", "pick up the block furthest from the basket and drop it in the basket", {{"red", "basket"}}},
      {"pickplace", "BLUE INTO THE BASKET", {{"blue", "basket"}}},
      {"pickplace", "I want the red piece in the basket, thanks!", {{"red", "basket"}}},
      {"pickplace", "put the block on the front left section in the basket", {{"red", "basket"}}},
      {"pickplace", "grab the one on t5 and put it in the bin", {{"green", "basket"}}},
      {"pickplace", "the block on the right goes into the basket", {{"blue", "basket"}}},
      {"pickplace", "Can you move the red block in to the basket?", {{"red", "basket"}}},
      {"pickplace", "put the second block from the left in the basket", {{"green", "basket"}}},
      {"pickplace", "place the cube that is closest to the basket inside it", {{"blue", "basket"}}},
      {"pickplace", "move the bluee block into the basket", {{"blue", "basket"}}},
      {"pickplace", "Hey robot, drop the center one in the basket please", {{"green", "basket"}}},
      {"pickplace", "let's get the rightmost piece into the basket", {{"blue", "basket"}}},
      // ---- stack
      {"stack", "stack red, green, blue on t6", {{"red", "t6"}, {"green", "red"}, {"blue", "green"}}},
      {"stack",
       "build a tower on the front right section with red at the bottom, green in the middle and blue on top",
       {{"red", "t6"}, {"green", "red"}, {"blue", "green"}}},
      {"stack", "blue on green on red on t3", {{"red", "t3"}, {"green", "red"}, {"blue", "green"}}},
      {"stack",
       "Put red at the bottom then green then blue, on section 1",
       {{"red", "t1"}, {"green", "red"}, {"blue", "green"}}},
      {"stack",
       "could you make a tower of red, green and blue from bottom to top on the left side please",
       {{"red", "t4"}, {"green", "red"}, {"blue", "green"}}},
      {"stack", "flip the stack", {{"blue", "t2"}, {"red", "blue"}, {"green", "red"}}},
      {"stack", "reverse the order of the tower", {{"blue", "t2"}, {"red", "blue"}, {"green", "red"}}},
      {"stack", "turn the tower upside-down", {{"blue", "t2"}, {"red", "blue"}, {"green", "red"}}},
      {"stack",
       "pile the cubes on t5: blue at the bottom, then red, green on top",
       {{"blue", "t5"}, {"red", "blue"}, {"green", "red"}}},
      {"stack",
       "stack green on top of red on top of blue on the back left",
       {{"blue", "t1"}, {"red", "blue"}, {"green", "red"}}},
      {"stack",
       "I'd like a stack on the front middle section: green at the bottom, blue in the middle, red on top",
       {{"green", "t5"}, {"blue", "green"}, {"red", "blue"}}},
      {"stack",
       "Build a tower of blue, green, red from top to bottom on t4",
       {{"red", "t4"}, {"green", "red"}, {"blue", "green"}}},
      {"stack",
       "stack all the blocks on the third section with red on the bottom and blue on top",
       {{"red", "t3"}, {"green", "red"}, {"blue", "green"}}},
      {"stack",
       "put the red block on t6, then the green one on it, then the blue one on top",
       {{"red", "t6"}, {"green", "red"}, {"blue", "green"}}},
      {"stack", "stack redd, green and blue on the right side", {{"red", "t6"}, {"green", "red"}, {"blue", "green"}}},
      {"stack",
       "make a tower on section four: red first, then green, then blue",
       {{"red", "t4"}, {"green", "red"}, {"blue", "green"}}},
      {"stack", "move the whole stack to t6 in the same order", {{"green", "t6"}, {"red", "green"}, {"blue", "red"}}},
      {"stack",
       "Tower on the front right: green bottom, red middle, blue top.",
       {{"green", "t6"}, {"red", "green"}, {"blue", "red"}}},
      {"stack",
       "please stack blue on red and red on green on the back right section",
       {{"green", "t3"}, {"red", "green"}, {"blue", "red"}}},
      {"stack",
       "restack the tower with blue at the bottom and green on top, where it is now",
       {{"blue", "t2"}, {"red", "blue"}, {"green", "red"}}},
      // ---- rearrange
      {"rearrange", "put the letters in alphabetical order", {{"x", "blue"}, {"y", "red"}, {"z", "green"}}},
      {"rearrange", "sort the letter cubes from A to Z, left to right", {{"x", "blue"}, {"y", "red"}, {"z", "green"}}},
      {"rearrange", "X on blue, Y on red, Z on green", {{"x", "blue"}, {"y", "red"}, {"z", "green"}}},
      {"rearrange", "arrange x y z in reverse alphabetical order", {{"z", "blue"}, {"y", "red"}, {"x", "green"}}},
      {"rearrange", "swap X and Y", {{"x", "blue"}, {"y", "green"}}},
      {"rearrange", "could you put Z on the green block and X on the red one", {{"z", "green"}, {"x", "red"}}},
      {"rearrange", "move block Y onto the back left section", {{"y", "t1"}}},
      {"rearrange",
       "Put the X block on top of the blue cube, Y on the red cube, and Z on the green cube, thanks",
       {{"x", "blue"}, {"y", "red"}, {"z", "green"}}},
      {"rearrange",
       "line up the letters alphabetically from left to right",
       {{"x", "blue"}, {"y", "red"}, {"z", "green"}}},
      {"rearrange", "order the letter blocks Z-Y-X from left to right", {{"z", "blue"}, {"y", "red"}, {"x", "green"}}},
      {"rearrange", "place y on green", {{"y", "green"}}},
      {"rearrange", "swap the block on red with the block on green", {{"z", "green"}, {"x", "red"}}},
      {"rearrange", "put Z on the leftmost colored block", {{"z", "blue"}}},
      {"rearrange",
       "rearrange the letters so they read X Y Z from left to right",
       {{"x", "blue"}, {"y", "red"}, {"z", "green"}}},
      {"rearrange", "put Z on blue, X on red and Y on green", {{"z", "blue"}, {"x", "red"}, {"y", "green"}}},
      {"rearrange", "sort the letters alphabeticaly", {{"x", "blue"}, {"y", "red"}, {"z", "green"}}},
      {"rearrange", "Put the Z block on section 3", {{"z", "t3"}}},
      {"rearrange", "move x onto the red block and z onto the green block", {{"x", "red"}, {"z", "green"}}},
      {"rearrange",
       "place the letters in the order X, Y, Z from left to right",
       {{"x", "blue"}, {"y", "red"}, {"z", "green"}}},
      {"rearrange", "hi, can you swap the letters X and Z?", {{"x", "red"}, {"z", "green"}}},
  };
  return all;
}

// Fresh: written after the reader was changed for the held-out set; measured once (25/30),
// then the reader was changed for what it showed.
const std::vector<Phrasing>& fresh_phrasings() {
  static const std::vector<Phrasing> all = {
      // ---- pick-and-place
      {"pickplace", "i need the blue one moved to the basket asap", {{"blue", "basket"}}},
      {"pickplace", "Put the cube that's on the far right into the basket.", {{"blue", "basket"}}},
      {"pickplace", "take the green block and put it into the container on the right", {{"green", "basket"}}},
      {"pickplace", "Move the block closest to the bin into the bin, thank you!", {{"blue", "basket"}}},
      {"pickplace", "RED BLOCK TO BASKET PLS", {{"red", "basket"}}},
      {"pickplace", "put the block at the left end into the basket", {{"red", "basket"}}},
      {"pickplace", "Can you place the center block inside the basket?", {{"green", "basket"}}},
      {"pickplace", "plz put the grene block into the basket", {{"green", "basket"}}},
      {"pickplace", "Place the block that is farthest away from the basket in the basket.", {{"red", "basket"}}},
      {"pickplace", "Let's put blue in the basket.", {{"blue", "basket"}}},
      // ---- stack
      {"stack",
       "Stack the blocks on t6 with green on the bottom, red next, and blue on top",
       {{"green", "t6"}, {"red", "green"}, {"blue", "red"}}},
      {"stack",
       "build a stack at the front left: blue, green, red from bottom to top",
       {{"blue", "t4"}, {"green", "blue"}, {"red", "green"}}},
      {"stack", "turn the stack over so blue is at the bottom", {{"blue", "t2"}, {"red", "blue"}, {"green", "red"}}},
      {"stack",
       "put red on the front centre section, green on red and blue on green",
       {{"red", "t5"}, {"green", "red"}, {"blue", "green"}}},
      {"stack",
       "I want a tower on the back right with green at the top, blue in the middle and red at the bottom",
       {{"red", "t3"}, {"blue", "red"}, {"green", "blue"}}},
      {"stack",
       "Move the whole tower onto section 6 without changing the order",
       {{"green", "t6"}, {"red", "green"}, {"blue", "red"}}},
      {"stack", "stack blue on green and red on blue, on t1", {{"green", "t1"}, {"blue", "green"}, {"red", "blue"}}},
      {"stack",
       "Please make one tower on t3: red first (bottom), then blue, then green on top.",
       {{"red", "t3"}, {"blue", "red"}, {"green", "blue"}}},
      {"stack", "reverse the order of the blocks in the stack", {{"blue", "t2"}, {"red", "blue"}, {"green", "red"}}},
      {"stack",
       "red on the bottom, green on top of red, blue on top of green — all on the back left section",
       {{"red", "t1"}, {"green", "red"}, {"blue", "green"}}},
      // ---- rearrange
      {"rearrange",
       "Put the X block on the blue block and the Y block on the green block",
       {{"x", "blue"}, {"y", "green"}}},
      {"rearrange",
       "arrange the letter cubes alphabetically, left to right, on top of the colored cubes",
       {{"x", "blue"}, {"y", "red"}, {"z", "green"}}},
      {"rearrange", "switch the positions of Y and Z", {{"y", "red"}, {"z", "blue"}}},
      {"rearrange", "Put Z on the back centre section and X on the red block", {{"z", "t2"}, {"x", "red"}}},
      {"rearrange", "rearrange: Z Y X from left to right", {{"z", "blue"}, {"y", "red"}, {"x", "green"}}},
      {"rearrange",
       "could you please order the letters from A to Z going left to right",
       {{"x", "blue"}, {"y", "red"}, {"z", "green"}}},
      {"rearrange",
       "move X onto blue and Y onto red, then put Z on green",
       {{"x", "blue"}, {"y", "red"}, {"z", "green"}}},
      {"rearrange",
       "place every letter block in reverse alphabetical order",
       {{"z", "blue"}, {"y", "red"}, {"x", "green"}}},
      {"rearrange", "Put block Y on the back left and block X on the back right", {{"y", "t1"}, {"x", "t3"}}},
      {"rearrange", "the letters should go X, Y, Z from left to right", {{"x", "blue"}, {"y", "red"}, {"z", "green"}}},
  };
  return all;
}

// A second fresh set, written after the changes for the first; measured once (22/30, one
// read wrong), then the reader was changed for what it showed, so it is no longer untouched.
const std::vector<Phrasing>& second_fresh_phrasings() {
  static const std::vector<Phrasing> all = {
      // ---- pick-and-place
      {"pickplace", "yo robot, green block in the bucket please", {{"green", "basket"}}},
      {"pickplace", "Put the red cube into the tray.", {{"red", "basket"}}},
      {"pickplace", "the block next to the basket goes in the basket", {{"blue", "basket"}}},
      {"pickplace", "Could you please take the cube in the middle and drop it in the basket?", {{"green", "basket"}}},
      {"pickplace", "Place the left-most block inside the basket", {{"red", "basket"}}},
      {"pickplace", "put the bleu block in the basket", {{"blue", "basket"}}},
      {"pickplace", "I'd appreciate it if you put the red block in the basket", {{"red", "basket"}}},
      {"pickplace", "Transfer the green piece over to the bin", {{"green", "basket"}}},
      {"pickplace", "red block, basket", {{"red", "basket"}}},
      {"pickplace", "put the block sitting on t6 in the basket", {{"blue", "basket"}}},
      // ---- stack
      {"stack",
       "stack red green and blue on the right side with red at the bottom",
       {{"red", "t6"}, {"green", "red"}, {"blue", "green"}}},
      {"stack", "Flip the tower so that green ends up on top", {{"blue", "t2"}, {"red", "blue"}, {"green", "red"}}},
      {"stack",
       "put blue on the table at t4, red on blue, and green on red",
       {{"blue", "t4"}, {"red", "blue"}, {"green", "red"}}},
      {"stack",
       "Make a tower at the back left, order from bottom: green, red, blue",
       {{"green", "t1"}, {"red", "green"}, {"blue", "red"}}},
      {"stack",
       "build me a stack on section 5 — blue on the bottom, green in the middle, red on top",
       {{"blue", "t5"}, {"green", "blue"}, {"red", "green"}}},
      {"stack", "move the tower over to t4", {{"green", "t4"}, {"red", "green"}, {"blue", "red"}}},
      {"stack",
       "Please put green onto t6 and then stack red and blue on top of it in that order",
       {{"green", "t6"}, {"red", "green"}, {"blue", "red"}}},
      {"stack", "reverse the blocks' order in the tower", {{"blue", "t2"}, {"red", "blue"}, {"green", "red"}}},
      {"stack",
       "tower of three on t3: blue, red, green (bottom to top)",
       {{"blue", "t3"}, {"red", "blue"}, {"green", "red"}}},
      {"stack",
       "I need red at the bottom, blue on it, and green on top of blue, on the front left",
       {{"red", "t4"}, {"blue", "red"}, {"green", "blue"}}},
      // ---- rearrange
      {"rearrange", "put the letters in order from A to Z", {{"x", "blue"}, {"y", "red"}, {"z", "green"}}},
      {"rearrange", "X onto blue, Z onto green, Y onto red", {{"x", "blue"}, {"z", "green"}, {"y", "red"}}},
      {"rearrange", "exchange the positions of X and Y", {{"x", "blue"}, {"y", "green"}}},
      {"rearrange", "Can you move letter Z to the back right section?", {{"z", "t3"}}},
      {"rearrange",
       "sort the letter blocks into reverse alphabetical order, left to right",
       {{"z", "blue"}, {"y", "red"}, {"x", "green"}}},
      {"rearrange", "put Y on the green block please", {{"y", "green"}}},
      {"rearrange",
       "arrange X, Y and Z so they read Z Y X from left to right",
       {{"z", "blue"}, {"y", "red"}, {"x", "green"}}},
      {"rearrange", "Move the letter sitting on the green block onto the red block", {{"x", "red"}}},
      {"rearrange",
       "put the X cube on t1, the Y cube on t2 and the Z cube on t3",
       {{"x", "t1"}, {"y", "t2"}, {"z", "t3"}}},
      {"rearrange",
       "alphabetical order from left to right on the colour blocks, please",
       {{"x", "blue"}, {"y", "red"}, {"z", "green"}}},
  };
  return all;
}

// A third fresh set, written after the changes for the second; measured once (27/30, one
// read wrong), then the reader was changed for what it showed.
const std::vector<Phrasing>& third_fresh_phrasings() {
  static const std::vector<Phrasing> all = {
      // ---- pick-and-place
      {"pickplace", "Grab the red cube and put it in the bucket, cheers", {{"red", "basket"}}},
      {"pickplace", "blue block into the basket now please", {{"blue", "basket"}}},
      {"pickplace", "Move the block standing in the centre to the basket.", {{"green", "basket"}}},
      {"pickplace", "put the block furthest to the left in the basket", {{"red", "basket"}}},
      {"pickplace", "Would you put the green cube in the bin for me?", {{"green", "basket"}}},
      {"pickplace", "place the block closest to the basket in the basket", {{"blue", "basket"}}},
      {"pickplace", "Put the rightmost cube in the container.", {{"blue", "basket"}}},
      {"pickplace", "red one in the bin", {{"red", "basket"}}},
      {"pickplace", "please move the block on t4 over to the basket", {{"red", "basket"}}},
      {"pickplace", "I want the green block put inside the basket", {{"green", "basket"}}},
      // ---- stack
      {"stack",
       "Build a tower on t1 from the bottom up: blue, green, red",
       {{"blue", "t1"}, {"green", "blue"}, {"red", "green"}}},
      {"stack",
       "place green on t3, red on top of green, and blue on top of red",
       {{"green", "t3"}, {"red", "green"}, {"blue", "red"}}},
      {"stack", "Turn the stack upside-down and put it on t5", {{"blue", "t5"}, {"red", "blue"}, {"green", "red"}}},
      {"stack",
       "stack all of them on the front-right section, green lowest, then blue, then red",
       {{"green", "t6"}, {"blue", "green"}, {"red", "blue"}}},
      {"stack",
       "make one pile on t4 with red on top, green in the middle, and blue at the bottom",
       {{"blue", "t4"}, {"green", "blue"}, {"red", "green"}}},
      {"stack",
       "could you restack the blocks on section 3 as red, blue, green from the bottom",
       {{"red", "t3"}, {"blue", "red"}, {"green", "blue"}}},
      {"stack", "move the entire stack to the back left", {{"green", "t1"}, {"red", "green"}, {"blue", "red"}}},
      {"stack", "Put the tower back together on t6 but reversed", {{"blue", "t6"}, {"red", "blue"}, {"green", "red"}}},
      {"stack", "stack: green (bottom), blue, red (top), on t2", {{"green", "t2"}, {"blue", "green"}, {"red", "blue"}}},
      {"stack",
       "Please make a stack of red on blue on green at t6",
       {{"green", "t6"}, {"blue", "green"}, {"red", "blue"}}},
      // ---- rearrange
      {"rearrange",
       "put the letter blocks on the colored blocks in alphabetical order from left to right",
       {{"x", "blue"}, {"y", "red"}, {"z", "green"}}},
      {"rearrange", "Z goes on blue, Y goes on red, X goes on green", {{"z", "blue"}, {"y", "red"}, {"x", "green"}}},
      {"rearrange", "swap the X and Z blocks please", {{"x", "red"}, {"z", "green"}}},
      {"rearrange", "put the Z on the green one and the X on the blue one", {{"z", "green"}, {"x", "blue"}}},
      {"rearrange", "order the letters Z, Y, X from left to right", {{"z", "blue"}, {"y", "red"}, {"x", "green"}}},
      {"rearrange", "move block X to section 1 and block Z to section 2", {{"x", "t1"}, {"z", "t2"}}},
      {"rearrange",
       "arrange the letters so that they are in alphabetical order",
       {{"x", "blue"}, {"y", "red"}, {"z", "green"}}},
      {"rearrange", "Take the Y off the blue block and place it on the red block", {{"y", "red"}}},
      {"rearrange",
       "line the letters up in reverse alphabetical order from left to right",
       {{"z", "blue"}, {"y", "red"}, {"x", "green"}}},
      {"rearrange", "put X on the block that Y is sitting on", {{"x", "blue"}}},
  };
  return all;
}

// The last set, written after every change and measured once, untouched since: the
// generalisation estimate reported in docs/llm-simulator.md ("How well it reads").
const std::vector<Phrasing>& untouched_phrasings() {
  static const std::vector<Phrasing> all = {
      // ---- pick-and-place
      {"pickplace", "Please drop the red block into the basket.", {{"red", "basket"}}},
      {"pickplace", "blue cube -> bin", {{"blue", "basket"}}},
      {"pickplace", "Put the block at the far right into the basket", {{"blue", "basket"}}},
      {"pickplace", "move the green one over to the container please", {{"green", "basket"}}},
      {"pickplace", "Can you get the block that's furthest from the basket into it?", {{"red", "basket"}}},
      {"pickplace", "put the one sitting in the middle in the basket", {{"green", "basket"}}},
      {"pickplace", "Place the gren cube in the basket", {{"green", "basket"}}},
      {"pickplace", "pick up the leftmost block and put it in the tray", {{"red", "basket"}}},
      {"pickplace", "transfer the red block to the basket, thanks a lot", {{"red", "basket"}}},
      {"pickplace", "Into the basket with the blue block, please", {{"blue", "basket"}}},
      // ---- stack
      {"stack",
       "stack green on red on blue on the front left section",
       {{"blue", "t4"}, {"red", "blue"}, {"green", "red"}}},
      {"stack",
       "Put blue at the bottom, red in the middle and green at the top, all on t5",
       {{"blue", "t5"}, {"red", "blue"}, {"green", "red"}}},
      {"stack", "invert the stack please", {{"blue", "t2"}, {"red", "blue"}, {"green", "red"}}},
      {"stack",
       "Build a three-block tower on t6: green, then red, then blue on top",
       {{"green", "t6"}, {"red", "green"}, {"blue", "red"}}},
      {"stack", "move the stack onto the front right section", {{"green", "t6"}, {"red", "green"}, {"blue", "red"}}},
      {"stack",
       "I'd like red on t1, green on red and blue on green",
       {{"red", "t1"}, {"green", "red"}, {"blue", "green"}}},
      {"stack",
       "make a tower on the middle of the back row with blue at the bottom, then red, then green",
       {{"blue", "t2"}, {"red", "blue"}, {"green", "red"}}},
      {"stack",
       "pile them up on t3, red first, then blue, then green",
       {{"red", "t3"}, {"blue", "red"}, {"green", "blue"}}},
      {"stack", "the stack upside down please", {{"blue", "t2"}, {"red", "blue"}, {"green", "red"}}},
      {"stack",
       "stack blue onto green, then red onto blue, on the back right",
       {{"green", "t3"}, {"blue", "green"}, {"red", "blue"}}},
      // ---- rearrange
      {"rearrange", "put the letters into alphabetical order", {{"x", "blue"}, {"y", "red"}, {"z", "green"}}},
      {"rearrange", "X on the blue block and Y on the red block please", {{"x", "blue"}, {"y", "red"}}},
      {"rearrange", "can you switch Y and Z?", {{"y", "red"}, {"z", "blue"}}},
      {"rearrange", "Put the Y onto t3", {{"y", "t3"}}},
      {"rearrange",
       "arrange the lettered cubes in reverse alphabetical order",
       {{"z", "blue"}, {"y", "red"}, {"x", "green"}}},
      {"rearrange", "place Z on the green cube, X on the red cube", {{"z", "green"}, {"x", "red"}}},
      {"rearrange", "order the letters from left to right: Y, X, Z", {{"y", "blue"}, {"x", "red"}, {"z", "green"}}},
      {"rearrange", "move the letter on the red block to the back centre section", {{"z", "t2"}}},
      {"rearrange", "put x onto the blue one, y onto the green one", {{"x", "blue"}, {"y", "green"}}},
      {"rearrange",
       "Alphabetize the letter blocks left to right, please.",
       {{"x", "blue"}, {"y", "red"}, {"z", "green"}}},
  };
  return all;
}

const world::Scene& scene(const std::string& name) {
  static const world::Scene pickplace = test::shipped_scene("pickplace");
  static const world::Scene stack = test::shipped_scene("stack");
  static const world::Scene rearrange = test::shipped_scene("rearrange");
  return name == "pickplace" ? pickplace : name == "stack" ? stack : rearrange;
}

world::StructuredGoal goal_of(const world::World& world, const std::vector<std::pair<const char*, const char*>>& g) {
  world::StructuredGoal goal;
  for (const auto& [block, on] : g)
    goal.placements.push_back(
        {block, world.block(on) != nullptr ? world::Support::block(on) : world::Support::table(on)});
  return goal;
}

std::string show(const world::StructuredGoal& goal) {
  std::string out;
  for (const world::GoalPlacement& p : goal.placements) out += (out.empty() ? "" : ", ") + p.block + " on " + p.on.id;
  return out;
}

// The same placements in any order.
bool same_placements(const world::StructuredGoal& a, const world::StructuredGoal& b) {
  const auto key = [](const world::StructuredGoal& g) {
    std::vector<std::string> out;
    for (const world::GoalPlacement& p : g.placements) out.push_back(p.block + " " + p.on.id);
    std::sort(out.begin(), out.end());
    return out;
  };
  return key(a) == key(b);
}

std::shared_ptr<llm::SimulationContext> context(const world::Scene& s, const std::string& goal) {
  auto c = std::make_shared<llm::SimulationContext>();
  c->world = s.world;
  c->tasks = s.tasks;
  c->goal_text = goal;
  c->problem_name = s.name;
  return c;
}

llm::Request formulate(std::shared_ptr<const llm::SimulationContext> c) {
  llm::Request r;
  r.purpose = "formulate";
  r.messages.push_back({llm::Role::User, "The prompt, which the simulator does not read.", {}});
  r.simulation = std::move(c);
  return r;
}

llm::SimulatedConfig no_faults() {
  llm::SimulatedConfig c;
  c.rates = llm::FaultRates();
  return c;
}

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

// A refusal names the part it did not read: some quoted '…' span of its message is words
// of the goal (or a block or section the goal named).
bool names_a_part(const std::string& message, const std::string& goal) {
  const std::string text = lower(goal);
  for (std::size_t at = message.find('\''); at != std::string::npos;) {
    const std::size_t close = message.find('\'', at + 1);
    if (close == std::string::npos) break;
    const std::string part = lower(message.substr(at + 1, close - at - 1));
    if (!part.empty() && contains(text, part)) return true;
    at = message.find('\'', close + 1);
  }
  return false;
}

struct Score {
  int correct = 0, wrong = 0, refused = 0;
  std::string failures;  // one line each: WRONG or refused, with the reading or the message
  std::string bad_refusals;
};

// Reads every phrasing of a set: right, wrong, or refused; a refusal must come from the
// simulator as llm.not-understood in one line naming the part and listing goals it reads.
Score score(const std::vector<Phrasing>& set) {
  Score out;
  llm::SimulatedBackend sim(no_faults());
  for (const Phrasing& p : set) {
    const world::Scene& s = scene(p.scene);
    const world::StructuredGoal expected = goal_of(s.world, p.goal);
    const llm::GoalReading r = llm::read_goal(s.world, p.text);
    if (r.ok() && *r.goal == expected) {
      ++out.correct;
      continue;
    }
    if (r.ok()) {
      ++out.wrong;
      out.failures += std::string("  WRONG  ") + p.scene + ": \"" + p.text + "\" read as " + show(*r.goal) +
                      ", meant " + show(expected) + "\n";
      continue;
    }
    ++out.refused;
    out.failures += std::string("  refused ") + p.scene + ": \"" + p.text + "\": " + r.problem + "\n";
    const llm::Result answer = sim.complete(formulate(context(s, p.text)));
    const std::string& m = answer.error.message;
    bool lists = true;
    for (const world::Task& t : s.tasks) lists = lists && contains(m, "\"" + t.phrasings.front() + "\"");
    if (answer.ok() || answer.error.code != llm::kNotUnderstood || contains(m, "\n") ||
        !contains(m, "did not understand") || !names_a_part(r.problem, p.text) || !lists)
      out.bad_refusals += std::string("  ") + p.text + ": " + m + "\n";
  }
  return out;
}

}  // namespace

class TestLlmSimGoals : public QObject {
  Q_OBJECT

  // A set of phrasings, `per_scene` per task family: none a scene's own phrasing, each
  // expected goal a consistent one; the share read as meant is printed and must be 90 %,
  // none may be read otherwise, and every refusal must say what it did not read.
  static void check_set(const std::vector<Phrasing>& set, const char* name, int per_scene) {
    std::map<std::string, int> counts;
    for (const Phrasing& p : set) {
      const world::Scene& s = scene(p.scene);
      ++counts[p.scene];
      QVERIFY2(llm::match_task(s.tasks, p.text) == nullptr, p.text);
      QVERIFY2(world::check_goal(s.world, goal_of(s.world, p.goal)).empty(), p.text);
    }
    for (const char* family : {"pickplace", "stack", "rearrange"}) QCOMPARE(counts[family], per_scene);
    const Score r = score(set);
    const int total = static_cast<int>(set.size());
    std::printf(
        "simulated LLM goal language, %s set: %d/%d operator phrasings understood correctly (%.1f %%), %d read "
        "wrong, %d refused\n%s",
        name, r.correct, total, 100.0 * r.correct / total, r.wrong, r.refused, r.failures.c_str());
    std::fflush(stdout);
    QVERIFY2(r.wrong == 0, r.failures.c_str());
    QVERIFY2(r.bad_refusals.empty(), r.bad_refusals.c_str());
    QVERIFY2(r.correct * 10 >= total * 9, r.failures.c_str());
  }

 private slots:
  void sixtyOperatorPhrasingsReadAsMeant() { check_set(phrasings(), "the author's", 20); }

  // The held-out sets: the same bar, on phrasings the reader was not built from.
  void heldOutPhrasings() { check_set(held_out_phrasings(), "held-out", 20); }
  void freshPhrasings() { check_set(fresh_phrasings(), "fresh", 10); }
  void secondFreshPhrasings() { check_set(second_fresh_phrasings(), "second fresh", 10); }
  void thirdFreshPhrasings() { check_set(third_fresh_phrasings(), "third fresh", 10); }
  void untouchedPhrasings() { check_set(untouched_phrasings(), "untouched", 10); }

  // Where the language reads a catalogued phrasing too (the shipped scenes' and generated
  // scenarios'), it reads the catalogued goal's placements (a conjunction: the catalogue
  // may list them in another order): the two never disagree on a goal.
  void catalogPhrasingsItReadsGiveTheirGoals() {
    std::vector<world::Scene> scenes = {scene("pickplace"), scene("stack"), scene("rearrange")};
    for (world::TaskKind kind : {world::TaskKind::PickPlace, world::TaskKind::Stack, world::TaskKind::Rearrange})
      for (std::uint64_t seed = 1; seed <= 24; ++seed) scenes.push_back(world::generate_scenario(kind, seed).scene);
    int read = 0, total = 0;
    for (const world::Scene& s : scenes) {
      for (const world::Task& t : s.tasks) {
        for (const std::string& text : t.phrasings) {
          ++total;
          const llm::GoalReading r = llm::read_goal(s.world, text);
          if (!r.ok()) continue;
          ++read;
          QVERIFY2(same_placements(*r.goal, t.goal),
                   (s.name + ": \"" + text + "\" read as " + show(*r.goal) + ", catalogued " + show(t.goal)).c_str());
        }
      }
    }
    std::printf("catalogued phrasings the goal language reads too: %d/%d\n", read, total);
    QVERIFY(read * 10 >= total * 9);
  }

  // What is read goes through the simulator: the problem's goal is the reading.
  void theSimulatorWritesTheReadGoal() {
    llm::SimulatedBackend sim(no_faults());
    const world::Scene& s = scene("stack");
    const llm::Result r = sim.complete(formulate(context(s, "please flip the tower upside down")));
    QVERIFY(r.ok());
    for (const char* atom : {"(on-table blue t2)", "(on red blue)", "(on green red)"})
      QVERIFY2(contains(r.response->text, atom), r.response->text.c_str());
    QVERIFY(r.response->simulated);
  }

  void goalsItMustNotRead_data() {
    QTest::addColumn<QString>("scene");
    QTest::addColumn<QString>("goal");
    QTest::addColumn<QString>("named");  // the part the message must name
    QTest::newRow("colour not in scene") << "pickplace"
                                         << "put the purple block in the basket"
                                         << "'purple'";
    QTest::newRow("gibberish") << "pickplace"
                               << "asdf qwerty"
                               << "'asdf'";
    QTest::newRow("placed twice") << "pickplace"
                                  << "put red in the basket and red on t3"
                                  << "'red' twice";
    QTest::newRow("two in the basket") << "pickplace"
                                       << "put red and green in the basket"
                                       << "'basket'";
    QTest::newRow("on itself") << "pickplace"
                               << "put red on red"
                               << "'red' on itself";
    QTest::newRow("negation") << "pickplace"
                              << "don't put red in the basket"
                              << "'don't'";
    QTest::newRow("vague place") << "pickplace"
                                 << "put the red block somewhere nice"
                                 << "'somewhere'";
    QTest::newRow("cycle") << "stack"
                           << "stack blue on green and green on blue"
                           << "'blue' on itself";
    QTest::newRow("unknown word") << "stack"
                                  << "make a pyramid"
                                  << "'pyramid'";
    QTest::newRow("no such section") << "stack"
                                     << "put red on t9"
                                     << "'t9'";
    QTest::newRow("no order") << "stack"
                              << "stack the blocks"
                              << "'the blocks'";
    QTest::newRow("letter not in scene") << "rearrange"
                                         << "put block Q on blue"
                                         << "'Q'";
    QTest::newRow("colour not in scene, as a support") << "rearrange"
                                                       << "put X on the yellow block"
                                                       << "'yellow'";
    QTest::newRow("ambiguous position") << "rearrange"
                                        << "put X on the block on the left"
                                        << "'the block on the left' could be blue or Y";
    QTest::newRow("relation it does not read") << "rearrange"
                                               << "put X next to Y"
                                               << "'next to'";
    QTest::newRow("a position where another block stands") << "rearrange"
                                                           << "put X on the left, Y in the middle and Z on the right"
                                                           << "'the left' is t4, where blue stands";
    QTest::newRow("a description that is not so") << "pickplace"
                                                  << "put the blue block that is on t4 in the basket"
                                                  << "'that is on t4' is not so";
    QTest::newRow("a bare middle") << "stack"
                                   << "make tower: red down, green middle, blue up"
                                   << "'middle' does not say";
    QTest::newRow("no way for an order of letters") << "rearrange"
                                                    << "put the letters in order X, Y, Z"
                                                    << "'in the order' does not say which way";
    QTest::newRow("an English word near a colour") << "pickplace"
                                                   << "put the read block in the basket"
                                                   << "'read'";
    QTest::newRow("a slip that could be a negation") << "pickplace"
                                                     << "put red nto the basket"
                                                     << "'nto' (did you mean";
    QTest::newRow("too many slips") << "pickplace"
                                    << "plz mvoe teh gren blok itno the baskt"
                                    << "it reads no more";
  }

  void goalsItMustNotRead() {
    QFETCH(QString, scene);
    QFETCH(QString, goal);
    QFETCH(QString, named);
    const world::Scene& s = ::scene(scene.toStdString());
    QVERIFY(!llm::read_goal(s.world, goal.toStdString()).ok());
    llm::SimulatedBackend sim(no_faults());
    for (const char* purpose : {"formulate", "fix-problem"}) {
      llm::Request request = formulate(context(s, goal.toStdString()));
      request.purpose = purpose;
      const llm::Result r = sim.complete(request);
      QVERIFY2(!r.ok(), purpose);  // an error, not a chatty reply for the pipeline to re-ask
      QCOMPARE(r.error.code, std::string(llm::kNotUnderstood));
      const std::string& m = r.error.message;
      QVERIFY2(m.find('\n') == std::string::npos, m.c_str());
      QVERIFY2(contains(m, "did not understand"), m.c_str());
      QVERIFY2(contains(m, named.toStdString()), m.c_str());
      // …and goals it does read: the scene's tasks' first phrasings.
      for (const world::Task& t : s.tasks) QVERIFY2(contains(m, "\"" + t.phrasings.front() + "\""), m.c_str());
    }
  }

  // One slip in a word is read through where only one word of the vocabulary is that near
  // and the word is no English word of its own, and the reply says how it read it.
  void typosAreReadThroughOnlyWithoutDoubt() {
    const world::World& w = scene("pickplace").world;
    const auto read = [&w](const char* text) {
      const llm::GoalReading r = llm::read_goal(w, text);
      return r.ok() ? show(*r.goal) : "refused: " + r.problem;
    };
    QCOMPARE(read("put the gren block in the basket"), std::string("green on basket"));  // not grey: none here
    QCOMPARE(read("move the bluee block into the baskte"), std::string("blue on basket"));
    QCOMPARE(read("redd in teh basket"), std::string("red on basket"));  // two swapped: still all of it
    QCOMPARE(read("put the redblock in the basket"), std::string("red on basket"));
    QCOMPARE(read("move the rightmots cube into the bin"), std::string("blue on basket"));
    QCOMPARE(read("put the rde block in the basket"), std::string("red on basket"));
    QVERIFY(contains(read("put the rad block in the basket"), "'rad'"));      // too short to be sure
    QVERIFY(contains(read("put the greed block in the basket"), "'greed'"));  // an English word
    QVERIFY(contains(read("stak red on green"), "did you mean 'stay' or 'stack'?"));
    const llm::GoalReading r = llm::read_goal(w, "pls put the gren block in the baskt");
    QCOMPARE(r.corrections, (std::vector<std::string>{"'gren' as 'green'", "'baskt' as 'basket'"}));
    llm::SimulatedBackend sim(no_faults());
    const llm::Result answer = sim.complete(formulate(context(scene("pickplace"), "put the gren block in the basket")));
    QVERIFY(answer.ok());
    QVERIFY2(contains(answer.response->text, "(I read 'gren' as 'green')"), answer.response->text.c_str());
  }

  // No English word is taken for a slip (llm/sim_goal_english.h): every word of the
  // installed word list one slip from the vocabulary must be in the reader's own list,
  // which this names when the vocabulary has grown nearer to more of them.
  void noEnglishWordIsTakenForASlip() {
    std::ifstream list("/usr/share/dict/american-english");
    if (!list) QSKIP("no /usr/share/dict/american-english (Debian's wamerican) to check against");
    const auto& vocabulary = llm::detail::vocabulary();
    const auto known = [&](const std::string& w) {
      return std::find(vocabulary.begin(), vocabulary.end(), w) != vocabulary.end();
    };
    std::string missing;
    for (std::string word; std::getline(list, word);) {
      if (word.empty() ||
          !std::all_of(word.begin(), word.end(), [](unsigned char c) { return std::isalpha(c) && c < 0x80; }))
        continue;
      word = lower(word);
      if (known(word) || word == "blu" || word == "pleas") continue;
      const llm::detail::TypoGuess g =
          llm::detail::correct_typo(word, vocabulary, llm::detail::negations(), {}, llm::detail::synonym_groups());
      if (g.word.empty() || word == g.word + "s" || word == g.word + "es") continue;
      missing += " " + word + " (" + g.word + ")";
    }
    QVERIFY2(missing.empty(), ("English words read as slips, to add to sim_goal_english.cpp:" + missing).c_str());
  }

  // A scene without tasks still gets examples, built from its blocks, and they read.
  void examplesForASceneWithoutTasksAreReadable() {
    world::Scene s = scene("stack");
    s.tasks.clear();
    llm::SimulatedBackend sim(no_faults());
    const llm::Result r = sim.complete(formulate(context(s, "make a pyramid")));
    QVERIFY(!r.ok());
    QCOMPARE(r.error.code, std::string(llm::kNotUnderstood));
    std::vector<std::string> examples;
    const std::string& m = r.error.message;
    for (std::size_t at = m.find('"'); at != std::string::npos; at = m.find('"', m.find('"', at + 1) + 1))
      examples.push_back(m.substr(at + 1, m.find('"', at + 1) - at - 1));
    QCOMPARE(examples.size(), std::size_t{2});
    for (const std::string& e : examples) QVERIFY2(llm::read_goal(s.world, e).ok(), (e + " in: " + m).c_str());
    QVERIFY(sim.complete(formulate(context(s, examples.front()))).ok());
  }

  // A refusal draws nothing from the seeded stream: the answers around it are the seed's.
  void aRefusalLeavesTheSeededAnswersAlone() {
    const auto run = [](bool refusal_between) {
      llm::SimulatedConfig config;
      config.seed = 9;
      for (llm::FaultKind k : llm::fault_kinds(llm::FaultStage::Problem)) config.rates.set(k, 0.12);
      llm::SimulatedBackend sim(config);
      const world::Scene& s = scene("stack");
      std::vector<std::string> answers;
      for (int i = 0; i < 12; ++i) {
        if (refusal_between && i == 6 && sim.complete(formulate(context(s, "make a pyramid"))).ok())
          answers.push_back("the refusal was answered");
        const llm::Result r = sim.complete(formulate(context(s, i % 2 ? "reverse the stack" : "stack green on blue")));
        answers.push_back(r.ok() ? r.response->injected_fault + "\n" + r.response->text : r.error.message);
      }
      return answers;
    };
    QCOMPARE(run(true), run(false));
  }

  // Left and right, front and back come from where the sections are, not from their names
  // or labels: the operator faces +x, so left is +y and the front row has the smaller x.
  void positionsFollowTheSectionsRealCoordinates() {
    world::World w = scene("stack").world;
    for (world::TableSection& s : w.cell.sections) s.label = "mislabelled";
    const auto read = [&w](const char* text) {
      const llm::GoalReading r = llm::read_goal(w, text);
      return r.ok() ? show(*r.goal) : "refused: " + r.problem;
    };
    QCOMPARE(read("put blue on the right side"), std::string("blue on t6"));
    QCOMPARE(read("put blue on the back left"), std::string("blue on t1"));
    QCOMPARE(read("put blue at the back"), std::string("blue on t2"));    // a row alone: its centre section
    QCOMPARE(read("put blue in the middle"), std::string("blue on t5"));  // a column alone: its front section
    // t3 moved out to the right, beyond the other columns: now it alone is the right side.
    w.cell.sections[2].pose.position.y = -0.975;
    QCOMPARE(read("put blue on the right side"), std::string("blue on t3"));
    QCOMPARE(read("put blue on the back right"), std::string("blue on t3"));
    QVERIFY(contains(read("put blue on the front right"), "no section is at"));
  }

  void distancesAndTiesAreDecidedOneWay() {
    // In a tower, the block nearest the basket is the one an arm reaches first: the top.
    const world::World& stacked = scene("stack").world;
    llm::GoalReading r = llm::read_goal(stacked, "put the block closest to the basket in the basket");
    QVERIFY2(r.ok(), r.problem.c_str());
    QCOMPARE(show(*r.goal), std::string("blue on basket"));
    // Two towers equally far (red on t4 and blue on t6, either side of t5): no guess.
    r = llm::read_goal(scene("pickplace").world, "put the block closest to t5 in the basket");
    QVERIFY(!r.ok());
    QVERIFY2(contains(r.problem, "could be red or blue (they are equally far)"), r.problem.c_str());
  }

  // ---- through the pipeline -----------------------------------------------------------------

  void aFreeFormGoalReachesAPlan() {
    pipeline::Pipeline p(test::pipeline_input(
        "stack", "please build a tower on the left side with blue at the bottom, red in the middle and green on top",
        test::simulated_llm(false)));
    QVERIFY(p.perceive());
    QVERIFY(p.describe());
    QVERIFY(p.formulate());
    QVERIFY2(p.check(), p.session().attempts.back().failure_message.c_str());
    QVERIFY(p.plan());
    QVERIFY(p.current_plan().has_value());
    QVERIFY(!p.current_plan()->steps.empty());
    for (const char* atom : {"(on-table blue t4)", "(on red blue)", "(on green red)"})
      QVERIFY2(contains(p.session().problem, atom), p.session().problem.c_str());
  }

  void anUnreadableGoalEndsFormulateAtOnce() {
    pipeline::Pipeline p(
        test::pipeline_input("pickplace", "put the purple block in the basket", test::simulated_llm(false)));
    QCOMPARE(p.run(pipeline::Execute::None), std::string("failure"));
    const session::Session& s = p.session();
    QCOMPARE(s.failure, std::string(llm::kNotUnderstood));
    std::vector<const session::Attempt*> formulates;
    for (const session::Attempt& a : s.attempts) {
      QVERIFY2(a.failure != pipeline::kStuck && a.failure != llm::kFormatError, a.failure.c_str());
      QVERIFY(a.stage != nesy::session::Stage::Check);
      if (a.stage == nesy::session::Stage::Formulate) formulates.push_back(&a);
    }
    QCOMPARE(formulates.size(), std::size_t{1});  // not re-asked
    const session::Attempt& f = *formulates.front();
    QCOMPARE(f.failure, std::string(llm::kNotUnderstood));
    QVERIFY2(contains(f.failure_message, "'purple' is not a block in this scene"), f.failure_message.c_str());
    QVERIFY2(contains(f.failure_message, "\"move the block closest to the basket into it\""),
             f.failure_message.c_str());
    QVERIFY(f.reply.empty());
    QVERIFY(!p.replan_stage().has_value());  // nothing for Replan to fix
  }
};

QTEST_GUILESS_MAIN(TestLlmSimGoals)
#include "tst_llm_sim_goals.moc"
