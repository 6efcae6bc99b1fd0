// `poise contacts SCENE`: the low-level scene the builders derive from terrain + feet, as a poise-scene/1 file
// with exact rationals (so every figure can be checked by hand).
// poise-module: io
// poise-module: viz
#include <fstream>
#include <iostream>
#include <memory>

#include "cli_input.hpp"
#include "command.hpp"
#include "poise/io/scene_writer.hpp"
#include "poise/io/stance_builder.hpp"

namespace {

struct ContactsOptions {
  std::string scene, out;
};

void run_contacts(const ContactsOptions& o) {
  const poise::io::BuiltScene in = poise::cli::load_built_scene(o.scene);
  for (const std::string& n : in.read.notes) {
    std::cerr << "poise: note: " << n << "\n";
  }
  std::string text = poise::io::scene_to_json(in.read.scene);
  if (o.out.empty()) {
    std::cout << text;
    return;
  }
  std::ofstream f(o.out, std::ios::binary);
  f << text;
  if (!f) {
    throw poise::cli::BadInput("-o: cannot write " + o.out);
  }
  std::cout << o.out << "\n";
}

void setup_contacts(CLI::App& app) {
  auto o = std::make_shared<ContactsOptions>();
  auto* cmd = app.add_subcommand(
      "contacts", "print the derived low-level scene (terrain + feet turned into exact contacts) as poise-scene/1");
  cmd->add_option("SCENE", o->scene, "scene file (poise-scene/1 JSON; contacts and/or terrain + feet)")->required();
  cmd->add_option("-o,--output", o->out, "write the scene to this file instead of stdout");
  cmd->callback([o] { run_contacts(*o); });
}

}  // namespace

POISE_REGISTER_COMMAND("contacts", setup_contacts);
