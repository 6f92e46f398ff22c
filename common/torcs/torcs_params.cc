#include "common/torcs/torcs_params.h"

#include <fstream>
#include <iterator>

namespace remps {
namespace {

void EraseStylesheets(std::string& text) {
  for (size_t at = text.find("<?xml-stylesheet"); at != std::string::npos;
       at = text.find("<?xml-stylesheet", at)) {
    const size_t end = text.find("?>", at);
    if (end == std::string::npos) return;
    text.erase(at, end + 2 - at);
  }
}

// Drops a DOCTYPE with an internal subset and the references to the entities
// it declared; returns whether there was one.
bool EraseEntityDeclarations(std::string& text) {
  const size_t doctype = text.find("<!DOCTYPE");
  if (doctype == std::string::npos) return false;
  const size_t subset = text.find('[', doctype);
  if (subset == std::string::npos || subset > text.find('>', doctype)) {
    return false;
  }
  const size_t end = text.find("]>", subset);
  if (end == std::string::npos) return false;
  text.erase(doctype, end + 2 - doctype);
  return true;
}

void EraseEntityReferences(std::string& text) {
  for (size_t at = text.find('&'); at != std::string::npos;
       at = text.find('&', at)) {
    const size_t semicolon = text.find(';', at);
    const std::string entity = semicolon == std::string::npos
                                   ? ""
                                   : text.substr(at, semicolon - at + 1);
    const bool predefined = entity == "&amp;" || entity == "&lt;" ||
                            entity == "&gt;" || entity == "&quot;" ||
                            entity == "&apos;" || entity.rfind("&#", 0) == 0;
    if (!predefined && !entity.empty() &&
        entity.find_first_of(" <>\n") == std::string::npos) {
      text.erase(at, entity.size());
    } else {
      ++at;
    }
  }
}

}  // namespace

Status LoadTorcsParams(const std::filesystem::path& file,
                       tinyxml2::XMLDocument& doc) {
  std::ifstream in(file, std::ios::binary);
  if (!in) return IoError("cannot read " + file.string());
  std::string text((std::istreambuf_iterator<char>(in)),
                   std::istreambuf_iterator<char>());
  EraseStylesheets(text);
  if (EraseEntityDeclarations(text)) EraseEntityReferences(text);
  if (doc.Parse(text.data(), text.size()) != tinyxml2::XML_SUCCESS) {
    return InvalidArgumentError(file.string() + ": " + doc.ErrorStr());
  }
  if (doc.FirstChildElement("params") == nullptr) {
    return InvalidArgumentError(file.string() +
                                " is not a TORCS params document");
  }
  return OkStatus();
}

tinyxml2::XMLElement* TorcsChild(tinyxml2::XMLElement* parent, const char* tag,
                                 const std::string& name) {
  for (tinyxml2::XMLElement* e = parent->FirstChildElement(tag); e != nullptr;
       e = e->NextSiblingElement(tag)) {
    const char* n = e->Attribute("name");
    if (n != nullptr && name == n) return e;
  }
  return nullptr;
}

}  // namespace remps
